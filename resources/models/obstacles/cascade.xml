<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>25</height>
  <width>25</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>9.8999999999999999e-01</minHitRate>
    <maxFalseAlarm>5.0000000000000000e-01</maxFalseAlarm>
    <weightTrimRate>9.4999999999999996e-01</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>60</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>ALL</mode></featureParams>
  <stageNum>14</stageNum>
  <stages>
    <_>
      <maxWeakCount>56</maxWeakCount>
      <stageThreshold>-1.9066814184188843e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 6.7093679681420326e-03</internalNodes>
          <leafValues>
            -2.2693647444248199e-01 6.0107910633087158e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 4.4739539735019207e-03</internalNodes>
          <leafValues>
            -2.2812755405902863e-01 4.3446698784828186e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 1.0633871424943209e-03</internalNodes>
          <leafValues>
            2.2141709923744202e-01 -5.6438171863555908e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -1.5559060557279736e-04</internalNodes>
          <leafValues>
            -4.6268278360366821e-01 1.7318546772003174e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -9.6470555290579796e-03</internalNodes>
          <leafValues>
            4.5595949888229370e-01 -1.4037208259105682e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 1.0086454451084137e-02</internalNodes>
          <leafValues>
            -1.4832691848278046e-01 4.1780018806457520e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -3.3508748747408390e-03</internalNodes>
          <leafValues>
            3.5019841790199280e-01 -1.3161508738994598e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -6.5554599277675152e-03</internalNodes>
          <leafValues>
            2.6757514476776123e-01 -2.0162923634052277e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 6.1635434627532959e-02</internalNodes>
          <leafValues>
            9.5723278820514679e-02 -5.5071365833282471e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -8.0223853001371026e-04</internalNodes>
          <leafValues>
            -3.9958214759826660e-01 1.1352326720952988e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -8.3163278177380562e-03</internalNodes>
          <leafValues>
            3.0722233653068542e-01 -1.6055287420749664e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 5.2675064653158188e-03</internalNodes>
          <leafValues>
            -8.2809694111347198e-02 5.4136520624160767e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 1.2397271580994129e-02</internalNodes>
          <leafValues>
            9.2431873083114624e-02 -5.1560926437377930e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 -7.9067633487284184e-04</internalNodes>
          <leafValues>
            3.5266789793968201e-01 -1.2785896658897400e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 -8.1829022383317351e-04</internalNodes>
          <leafValues>
            2.3066921532154083e-01 -1.4876343309879303e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -2.3428332805633545e-01</internalNodes>
          <leafValues>
            -6.9985246658325195e-01 5.0669658929109573e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 3.2844516681507230e-04</internalNodes>
          <leafValues>
            1.4197663962841034e-01 -2.5839647650718689e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -4.9544111825525761e-03</internalNodes>
          <leafValues>
            2.7089744806289673e-01 -1.2884171307086945e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -5.3477362962439656e-04</internalNodes>
          <leafValues>
            1.7936274409294128e-01 -2.3276479542255402e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -7.1780811995267868e-03</internalNodes>
          <leafValues>
            2.0888163149356842e-01 -1.9151975214481354e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 8.1730040255934000e-04</internalNodes>
          <leafValues>
            -1.8340884149074554e-01 2.0123521983623505e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -4.5609934022650123e-04</internalNodes>
          <leafValues>
            2.5544953346252441e-01 -1.2694954872131348e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 -1.5228552743792534e-02</internalNodes>
          <leafValues>
            2.2142583131790161e-01 -1.2806177139282227e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -1.4062810223549604e-03</internalNodes>
          <leafValues>
            -3.2119598984718323e-01 8.6316064000129700e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 -3.6300204694271088e-02</internalNodes>
          <leafValues>
            5.3506654500961304e-01 -6.1060879379510880e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 3.4274673461914062e-01</internalNodes>
          <leafValues>
            -5.2759125828742981e-02 5.0861603021621704e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 2.3442900273948908e-03</internalNodes>
          <leafValues>
            -1.2391588836908340e-01 2.5248071551322937e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 7.1990466676652431e-04</internalNodes>
          <leafValues>
            1.0951731353998184e-01 -2.8643915057182312e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 -7.2516943328082561e-04</internalNodes>
          <leafValues>
            2.6065734028816223e-01 -1.2659022212028503e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -1.9341716542840004e-02</internalNodes>
          <leafValues>
            3.1431844830513000e-01 -9.5281228423118591e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -1.8311290070414543e-02</internalNodes>
          <leafValues>
            3.2348561286926270e-01 -9.5778048038482666e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -2.8492609038949013e-02</internalNodes>
          <leafValues>
            -6.5089339017868042e-01 5.6181259453296661e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 -5.6772679090499878e-03</internalNodes>
          <leafValues>
            4.2572870850563049e-01 -8.1213325262069702e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 2.9664754867553711e-02</internalNodes>
          <leafValues>
            5.4121363908052444e-02 -6.1273598670959473e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -8.1145856529474258e-04</internalNodes>
          <leafValues>
            1.4550338685512543e-01 -2.1695342659950256e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 -2.3093619383871555e-03</internalNodes>
          <leafValues>
            2.3162245750427246e-01 -1.3992752134799957e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -7.2535076178610325e-03</internalNodes>
          <leafValues>
            -5.5236172676086426e-01 4.5894116163253784e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -8.0377124249935150e-03</internalNodes>
          <leafValues>
            3.2420721650123596e-01 -7.8745916485786438e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -1.0986323468387127e-03</internalNodes>
          <leafValues>
            1.7853371798992157e-01 -1.3763259351253510e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -1.8065370619297028e-02</internalNodes>
          <leafValues>
            -6.2329161167144775e-01 4.4704873114824295e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -2.9101723432540894e-01</internalNodes>
          <leafValues>
            1.9572904706001282e-01 -1.3083767890930176e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -3.4146751277148724e-03</internalNodes>
          <leafValues>
            3.1935948133468628e-01 -9.2894546687602997e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 -5.9348382055759430e-03</internalNodes>
          <leafValues>
            -2.9597938060760498e-01 9.7260467708110809e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 4.2455727234482765e-03</internalNodes>
          <leafValues>
            1.1030747741460800e-01 -2.3311293125152588e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -2.1114540868438780e-04</internalNodes>
          <leafValues>
            2.3101538419723511e-01 -1.1827678233385086e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -4.2673880234360695e-03</internalNodes>
          <leafValues>
            2.5461193919181824e-01 -9.3199990689754486e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 2.5075655430555344e-03</internalNodes>
          <leafValues>
            -1.2228146195411682e-01 2.2815932333469391e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 8.2911370554938912e-05</internalNodes>
          <leafValues>
            -2.1963587403297424e-01 1.1334723979234695e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -6.9756284356117249e-02</internalNodes>
          <leafValues>
            -4.5886361598968506e-01 4.5983750373125076e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -1.5533225610852242e-02</internalNodes>
          <leafValues>
            2.0844440162181854e-01 -1.1736743152141571e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 -8.6476517026312649e-05</internalNodes>
          <leafValues>
            1.2555882334709167e-01 -1.9427645206451416e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 1.3167472556233406e-02</internalNodes>
          <leafValues>
            -4.5637965202331543e-02 5.3195720911026001e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 1.4903781935572624e-02</internalNodes>
          <leafValues>
            -6.3132837414741516e-02 3.3751535415649414e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 2.5426276028156281e-02</internalNodes>
          <leafValues>
            5.7914521545171738e-02 -4.0038147568702698e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 -1.1078533716499805e-02</internalNodes>
          <leafValues>
            2.9210266470909119e-01 -7.9977214336395264e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -6.4150348305702209e-02</internalNodes>
          <leafValues>
            -7.2370481491088867e-01 3.6027800291776657e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-2.1655890941619873e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 55 2.6803189888596535e-02</internalNodes>
          <leafValues>
            -2.1046856045722961e-01 5.8699828386306763e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -9.1574601829051971e-03</internalNodes>
          <leafValues>
            3.6895990371704102e-01 -2.3798483610153198e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 9.5753894129302353e-06</internalNodes>
          <leafValues>
            -3.5137113928794861e-01 1.7464536428451538e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 3.5776510834693909e-02</internalNodes>
          <leafValues>
            8.0902017652988434e-02 -5.9206825494766235e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 -4.9165310338139534e-04</internalNodes>
          <leafValues>
            1.9071085751056671e-01 -2.5290161371231079e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 2.4464535526931286e-03</internalNodes>
          <leafValues>
            -1.4692133665084839e-01 3.2306933403015137e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 -2.5985962711274624e-03</internalNodes>
          <leafValues>
            3.8602244853973389e-01 -1.4542710781097412e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 -3.1587369740009308e-02</internalNodes>
          <leafValues>
            -5.3545701503753662e-01 9.2170879244804382e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 -5.9788851067423820e-03</internalNodes>
          <leafValues>
            2.8086259961128235e-01 -1.5786920487880707e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 -4.6521935611963272e-02</internalNodes>
          <leafValues>
            4.3929454684257507e-01 -1.1765512824058533e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 1.9264020025730133e-02</internalNodes>
          <leafValues>
            -1.1558472365140915e-01 3.4418126940727234e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 1.6710797790437937e-03</internalNodes>
          <leafValues>
            -1.3269369304180145e-01 3.0837664008140564e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 5.0732172094285488e-03</internalNodes>
          <leafValues>
            1.2275292724370956e-01 -3.3118534088134766e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 1.9734681118279696e-03</internalNodes>
          <leafValues>
            -2.6791980862617493e-01 1.4892852306365967e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 1.9046199321746826e-01</internalNodes>
          <leafValues>
            3.7822943180799484e-02 -7.7424395084381104e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 1.4272075146436691e-02</internalNodes>
          <leafValues>
            -1.0750027000904083e-01 3.0613631010055542e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 -3.6699385382235050e-03</internalNodes>
          <leafValues>
            2.2323757410049438e-01 -1.2886407971382141e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 -7.1252733469009399e-02</internalNodes>
          <leafValues>
            -8.1623256206512451e-01 3.4193426370620728e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 6.2988670542836189e-03</internalNodes>
          <leafValues>
            -7.3260992765426636e-02 3.8923171162605286e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 6.6943228244781494e-02</internalNodes>
          <leafValues>
            5.4399184882640839e-02 -5.3533041477203369e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 -6.3775158487260342e-03</internalNodes>
          <leafValues>
            3.2770848274230957e-01 -8.8787913322448730e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -3.4108909312635660e-04</internalNodes>
          <leafValues>
            1.6991138458251953e-01 -1.8227030336856842e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 -3.3830010797828436e-03</internalNodes>
          <leafValues>
            -3.5244709253311157e-01 8.5349477827548981e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 -9.0457275509834290e-03</internalNodes>
          <leafValues>
            2.1180005371570587e-01 -1.2562927603721619e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 4.7584882378578186e-01</internalNodes>
          <leafValues>
            -5.8141700923442841e-02 5.3378069400787354e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 -4.0852490928955376e-04</internalNodes>
          <leafValues>
            1.4309523999691010e-01 -1.9253928959369659e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 -4.5308265835046768e-03</internalNodes>
          <leafValues>
            2.5069570541381836e-01 -1.1326973140239716e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 -1.2315956410020590e-03</internalNodes>
          <leafValues>
            1.5629534423351288e-01 -2.0594835281372070e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -6.9369550328701735e-04</internalNodes>
          <leafValues>
            1.3521555066108704e-01 -1.8919430673122406e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 3.1775154173374176e-02</internalNodes>
          <leafValues>
            -4.6990815550088882e-02 5.9346967935562134e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 -9.6430524718016386e-04</internalNodes>
          <leafValues>
            3.2498016953468323e-01 -7.4514254927635193e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 -6.8830937147140503e-02</internalNodes>
          <leafValues>
            -6.2790077924728394e-01 4.3653585016727448e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -1.7462022369727492e-03</internalNodes>
          <leafValues>
            3.1244584918022156e-01 -8.4352478384971619e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 -9.6799097955226898e-03</internalNodes>
          <leafValues>
            2.1528902649879456e-01 -1.0714774578809738e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 3.9833988994359970e-03</internalNodes>
          <leafValues>
            -3.9534378796815872e-02 5.7747745513916016e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 -1.7966390587389469e-03</internalNodes>
          <leafValues>
            2.3546729981899261e-01 -9.7638778388500214e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 2.3707807064056396e-02</internalNodes>
          <leafValues>
            6.8394534289836884e-02 -3.7603816390037537e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 6.5386863425374031e-03</internalNodes>
          <leafValues>
            -5.5025424808263779e-02 4.5702609419822693e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 -9.2481300234794617e-03</internalNodes>
          <leafValues>
            -2.9582250118255615e-01 7.1309126913547516e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 4.5179456472396851e-02</internalNodes>
          <leafValues>
            -6.2992155551910400e-02 4.3860110640525818e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 9.6478506922721863e-02</internalNodes>
          <leafValues>
            2.7613703161478043e-02 -8.2715666294097900e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 -4.0707728476263583e-04</internalNodes>
          <leafValues>
            1.3514466583728790e-01 -1.4048741757869720e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -1.8967135110870004e-04</internalNodes>
          <leafValues>
            1.8836291134357452e-01 -1.2650497257709503e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 1.5597944729961455e-04</internalNodes>
          <leafValues>
            9.8018348217010498e-02 -2.3959188163280487e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 -2.1854783408343792e-03</internalNodes>
          <leafValues>
            1.9983080029487610e-01 -9.2717275023460388e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 8.7580725550651550e-02</internalNodes>
          <leafValues>
            2.8834439814090729e-02 -7.0716202259063721e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 5.3508109413087368e-03</internalNodes>
          <leafValues>
            -7.8488759696483612e-02 2.9579749703407288e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 9.8692497704178095e-04</internalNodes>
          <leafValues>
            8.6445681750774384e-02 -2.4871990084648132e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 -5.7105841115117073e-03</internalNodes>
          <leafValues>
            2.4918556213378906e-01 -8.2082130014896393e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -1.1241933330893517e-02</internalNodes>
          <leafValues>
            1.4078164100646973e-01 -1.6371092200279236e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -8.1456098705530167e-03</internalNodes>
          <leafValues>
            2.8979042172431946e-01 -7.2095282375812531e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 -3.0415076762437820e-02</internalNodes>
          <leafValues>
            -5.0202310085296631e-01 4.6700738370418549e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 4.6042390167713165e-03</internalNodes>
          <leafValues>
            -6.1683330684900284e-02 3.1862285733222961e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 -4.4469836354255676e-01</internalNodes>
          <leafValues>
            8.6097764968872070e-01 -2.0369229838252068e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 -3.6854945123195648e-02</internalNodes>
          <leafValues>
            -4.5299354195594788e-01 5.2570905536413193e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 -9.5214201137423515e-03</internalNodes>
          <leafValues>
            1.8538507819175720e-01 -1.0563305020332336e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 6.7707812413573265e-03</internalNodes>
          <leafValues>
            -1.0618459433317184e-01 2.0336911082267761e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 2.2148690186440945e-03</internalNodes>
          <leafValues>
            7.1858443319797516e-02 -2.6713502407073975e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 -4.2660241015255451e-03</internalNodes>
          <leafValues>
            2.1697241067886353e-01 -1.0462228208780289e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 -2.0300394296646118e-01</internalNodes>
          <leafValues>
            -6.5590107440948486e-01 3.0788686126470566e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.7678046226501465e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 114 1.3805767521262169e-02</internalNodes>
          <leafValues>
            -2.0269274711608887e-01 5.0317215919494629e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 -2.8352225199341774e-03</internalNodes>
          <leafValues>
            3.8414907455444336e-01 -2.4962531030178070e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 -2.8704782016575336e-04</internalNodes>
          <leafValues>
            1.7015454173088074e-01 -3.8208338618278503e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 -7.9324766993522644e-03</internalNodes>
          <leafValues>
            5.2390635013580322e-01 -1.1199528723955154e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 -1.0536493733525276e-02</internalNodes>
          <leafValues>
            3.1957936286926270e-01 -1.5285609662532806e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -2.4583656340837479e-04</internalNodes>
          <leafValues>
            1.6230696439743042e-01 -3.2261618971824646e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 -5.1702908240258694e-03</internalNodes>
          <leafValues>
            -4.8153734207153320e-01 8.3475649356842041e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -4.3612197041511536e-03</internalNodes>
          <leafValues>
            2.8667271137237549e-01 -1.4407473802566528e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 -1.4849171042442322e-02</internalNodes>
          <leafValues>
            3.4164378046989441e-01 -1.0902347415685654e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 6.7358966916799545e-03</internalNodes>
          <leafValues>
            -1.1062031984329224e-01 3.6655139923095703e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 7.3054261505603790e-02</internalNodes>
          <leafValues>
            6.3455939292907715e-02 -5.9031254053115845e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -1.3625896535813808e-03</internalNodes>
          <leafValues>
            2.1640890836715698e-01 -1.8078099191188812e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 2.2481483756564558e-04</internalNodes>
          <leafValues>
            9.7375310957431793e-02 -3.4954112768173218e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 9.0234586969017982e-03</internalNodes>
          <leafValues>
            -1.2177715450525284e-01 3.3293369412422180e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 -2.6491601020097733e-03</internalNodes>
          <leafValues>
            2.6981544494628906e-01 -1.4621075987815857e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 4.5115798711776733e-02</internalNodes>
          <leafValues>
            4.2952407151460648e-02 -6.9302040338516235e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 1.5950915403664112e-03</internalNodes>
          <leafValues>
            -1.3194683194160461e-01 2.4194961786270142e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 2.2995649487711489e-05</internalNodes>
          <leafValues>
            -2.4606631696224213e-01 1.1036627739667892e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 -1.2970827519893646e-03</internalNodes>
          <leafValues>
            2.3569720983505249e-01 -1.2045047432184219e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 5.0984285771846771e-03</internalNodes>
          <leafValues>
            9.4644129276275635e-02 -3.1577077507972717e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 -1.2280326336622238e-03</internalNodes>
          <leafValues>
            2.9044327139854431e-01 -9.6318617463111877e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 -1.7998439725488424e-03</internalNodes>
          <leafValues>
            2.3489861190319061e-01 -1.5922476351261139e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 3.1325400341302156e-03</internalNodes>
          <leafValues>
            -1.0931813716888428e-01 2.5456801056861877e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 -1.5611982904374599e-02</internalNodes>
          <leafValues>
            1.7254245281219482e-01 -1.6712993383407593e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 -3.7289582192897797e-02</internalNodes>
          <leafValues>
            -4.8705869913101196e-01 5.1679670810699463e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 -5.7112433016300201e-02</internalNodes>
          <leafValues>
            6.0254287719726562e-01 -4.3873026967048645e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 -7.9970407485961914e-01</internalNodes>
          <leafValues>
            9.1853874921798706e-01 -2.1815318614244461e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 2.7346758171916008e-02</internalNodes>
          <leafValues>
            5.1514185965061188e-02 -5.1179790496826172e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 2.3726774379611015e-03</internalNodes>
          <leafValues>
            -1.2477651983499527e-01 1.9339630007743835e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 -5.6931637227535248e-03</internalNodes>
          <leafValues>
            2.4214786291122437e-01 -1.0766069591045380e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 1.8295363988727331e-03</internalNodes>
          <leafValues>
            -1.0653603076934814e-01 2.2104929387569427e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 4.2190417647361755e-01</internalNodes>
          <leafValues>
            -6.3703268766403198e-02 3.8156557083129883e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 -1.1930826585739851e-03</internalNodes>
          <leafValues>
            1.9513368606567383e-01 -1.0715208947658539e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 -4.6609900891780853e-04</internalNodes>
          <leafValues>
            1.0660493373870850e-01 -1.8953078985214233e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 1.0107179172337055e-02</internalNodes>
          <leafValues>
            5.4884847253561020e-02 -3.6556461453437805e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 -1.4507587766274810e-03</internalNodes>
          <leafValues>
            -2.1204838156700134e-01 9.7873240709304810e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 -2.1639758720993996e-02</internalNodes>
          <leafValues>
            2.7848091721534729e-01 -7.7448651194572449e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 -5.7537360116839409e-03</internalNodes>
          <leafValues>
            3.6966919898986816e-01 -5.3978819400072098e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 1.2749928236007690e-01</internalNodes>
          <leafValues>
            2.4791345000267029e-02 -8.8215118646621704e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 -1.0678409598767757e-02</internalNodes>
          <leafValues>
            3.8783270120620728e-01 -5.5986180901527405e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 -5.4428307339549065e-03</internalNodes>
          <leafValues>
            1.6537436842918396e-01 -1.1403037607669830e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 1.1135292152175680e-04</internalNodes>
          <leafValues>
            8.7245129048824310e-02 -2.5964906811714172e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 -3.0068608466535807e-03</internalNodes>
          <leafValues>
            2.0901568233966827e-01 -1.1673049628734589e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 -3.0345765408128500e-03</internalNodes>
          <leafValues>
            2.7436837553977966e-01 -7.9893574118614197e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 3.7702716886997223e-02</internalNodes>
          <leafValues>
            3.0687572434544563e-02 -6.3486546277999878e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 -5.5310770403593779e-04</internalNodes>
          <leafValues>
            1.3138683140277863e-01 -1.3966137170791626e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 3.4056448936462402e-01</internalNodes>
          <leafValues>
            -5.7169213891029358e-02 3.7937465310096741e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 3.9329323917627335e-03</internalNodes>
          <leafValues>
            5.9014666825532913e-02 -3.2512134313583374e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 9.5324311405420303e-03</internalNodes>
          <leafValues>
            -8.9581109583377838e-02 2.2509664297103882e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 2.6868404820561409e-03</internalNodes>
          <leafValues>
            1.8139402568340302e-01 -9.9949702620506287e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 -1.0634093996486627e-05</internalNodes>
          <leafValues>
            -2.3466497659683228e-01 8.4709569811820984e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 -2.0713347941637039e-02</internalNodes>
          <leafValues>
            -5.2405661344528198e-01 3.3294536173343658e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 -3.8909960538148880e-02</internalNodes>
          <leafValues>
            3.3756342530250549e-01 -6.9799751043319702e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 -6.5027532400563359e-04</internalNodes>
          <leafValues>
            1.8000803887844086e-01 -1.2470169365406036e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -4.8896297812461853e-04</internalNodes>
          <leafValues>
            -2.6538419723510742e-01 6.1614632606506348e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 1.5207430114969611e-03</internalNodes>
          <leafValues>
            -9.0659752488136292e-02 1.8321225047111511e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 1.0946129805233795e-05</internalNodes>
          <leafValues>
            7.6218359172344208e-02 -2.1567599475383759e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 -2.2949370741844177e-01</internalNodes>
          <leafValues>
            1.7270627617835999e-01 -1.0769610852003098e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 2.0732607226818800e-03</internalNodes>
          <leafValues>
            -6.7202433943748474e-02 2.5990742444992065e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 -1.2649608775973320e-02</internalNodes>
          <leafValues>
            3.6797806620597839e-01 -4.3112445622682571e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.6350290775299072e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 171 1.1409496888518333e-02</internalNodes>
          <leafValues>
            -1.7748984694480896e-01 4.3331977725028992e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 -1.3999069109559059e-02</internalNodes>
          <leafValues>
            3.4787324070930481e-01 -2.0992000401020050e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 -8.9317845413461328e-04</internalNodes>
          <leafValues>
            1.5715911984443665e-01 -2.8313514590263367e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 2.3633336240891367e-04</internalNodes>
          <leafValues>
            -3.5849002003669739e-01 1.1863092333078384e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 -6.6507300361990929e-03</internalNodes>
          <leafValues>
            2.5472697615623474e-01 -1.5412840247154236e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 4.8527419567108154e-03</internalNodes>
          <leafValues>
            -8.3953082561492920e-02 4.4800558686256409e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 -3.8977474905550480e-03</internalNodes>
          <leafValues>
            1.9844433665275574e-01 -2.3325893282890320e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 6.4941160380840302e-03</internalNodes>
          <leafValues>
            -1.2508490681648254e-01 2.2990655899047852e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 7.3676846921443939e-02</internalNodes>
          <leafValues>
            5.9450872242450714e-02 -5.4270046949386597e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 -4.4345026835799217e-03</internalNodes>
          <leafValues>
            3.0105373263359070e-01 -1.1285654455423355e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 -9.5713939517736435e-03</internalNodes>
          <leafValues>
            2.7194336056709290e-01 -9.5352768898010254e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 -7.6713273301720619e-04</internalNodes>
          <leafValues>
            1.5147787332534790e-01 -2.1059396862983704e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 -2.3063200060278177e-03</internalNodes>
          <leafValues>
            2.5084429979324341e-01 -1.2457194924354553e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 -2.2137138247489929e-01</internalNodes>
          <leafValues>
            -6.5602493286132812e-01 4.4031921774148941e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 -1.1747287353500724e-03</internalNodes>
          <leafValues>
            1.9467259943485260e-01 -1.5124565362930298e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 1.0785514116287231e-01</internalNodes>
          <leafValues>
            3.4986402839422226e-02 -8.5791242122650146e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 -6.3699362799525261e-03</internalNodes>
          <leafValues>
            3.6223858594894409e-01 -7.5403884053230286e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 3.4486091136932373e-01</internalNodes>
          <leafValues>
            -5.0308912992477417e-02 4.5065274834632874e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 3.3312283921986818e-03</internalNodes>
          <leafValues>
            -1.0444168001413345e-01 2.3922644555568695e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 -2.6835121214389801e-02</internalNodes>
          <leafValues>
            -4.4975340366363525e-01 5.6347053498029709e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 -3.6695958115160465e-03</internalNodes>
          <leafValues>
            2.1325781941413879e-01 -1.3314358890056610e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 -3.9523104205727577e-03</internalNodes>
          <leafValues>
            1.7736877501010895e-01 -1.3023269176483154e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 -4.8157628625631332e-03</internalNodes>
          <leafValues>
            2.3618775606155396e-01 -1.1332803964614868e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 -3.7635548505932093e-04</internalNodes>
          <leafValues>
            1.3549485802650452e-01 -1.9321444630622864e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 -2.3092972114682198e-03</internalNodes>
          <leafValues>
            2.1932360529899597e-01 -1.1167144030332565e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 6.8616624921560287e-03</internalNodes>
          <leafValues>
            -4.7356925904750824e-02 4.4920295476913452e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 2.1597545593976974e-02</internalNodes>
          <leafValues>
            6.1419650912284851e-02 -4.1422632336616516e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 3.4754820168018341e-02</internalNodes>
          <leafValues>
            -6.9342151284217834e-02 2.8637605905532837e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 2.2478177561424673e-04</internalNodes>
          <leafValues>
            -1.9819147884845734e-01 1.0646676272153854e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 9.1756153851747513e-03</internalNodes>
          <leafValues>
            -6.9922983646392822e-02 3.3908981084823608e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 1.9384954124689102e-02</internalNodes>
          <leafValues>
            -5.8718774467706680e-02 4.1340461373329163e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 4.0218017995357513e-02</internalNodes>
          <leafValues>
            6.8177342414855957e-02 -3.4849226474761963e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 4.3888399377465248e-03</internalNodes>
          <leafValues>
            -1.1031191796064377e-01 1.9964626431465149e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 -3.4116111695766449e-02</internalNodes>
          <leafValues>
            -4.3405851721763611e-01 5.5856280028820038e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 2.2023480385541916e-02</internalNodes>
          <leafValues>
            -9.7725495696067810e-02 2.5288757681846619e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 -1.1981744319200516e-03</internalNodes>
          <leafValues>
            1.3003389537334442e-01 -1.5346503257751465e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 -1.6881825868040323e-03</internalNodes>
          <leafValues>
            -2.2338286042213440e-01 9.4356827437877655e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 8.9244060218334198e-03</internalNodes>
          <leafValues>
            1.0380440950393677e-01 -2.3651945590972900e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 -1.3319514691829681e-03</internalNodes>
          <leafValues>
            2.4893786013126373e-01 -9.0024493634700775e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 1.0663685388863087e-03</internalNodes>
          <leafValues>
            -6.7549712955951691e-02 2.6382103562355042e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 1.4516510069370270e-01</internalNodes>
          <leafValues>
            2.9560744762420654e-02 -7.2083824872970581e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 5.0295576453208923e-02</internalNodes>
          <leafValues>
            3.4248583018779755e-02 -4.7568514943122864e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 1.5816895756870508e-03</internalNodes>
          <leafValues>
            -1.1484485864639282e-01 1.8605974316596985e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 -5.9629171155393124e-03</internalNodes>
          <leafValues>
            1.8984338641166687e-01 -9.9682368338108063e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 -5.4277982562780380e-02</internalNodes>
          <leafValues>
            5.0024443864822388e-01 -3.4859903156757355e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 -1.3573147356510162e-02</internalNodes>
          <leafValues>
            -8.3094787597656250e-01 2.4251502007246017e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 -4.9709004815667868e-04</internalNodes>
          <leafValues>
            1.4182081818580627e-01 -1.2401226162910461e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 -1.0500772623345256e-03</internalNodes>
          <leafValues>
            -3.0813840031623840e-01 5.5075071752071381e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 -6.2843635678291321e-03</internalNodes>
          <leafValues>
            1.8502794206142426e-01 -8.6578093469142914e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 -6.1703445389866829e-03</internalNodes>
          <leafValues>
            -2.8602707386016846e-01 5.9365238994359970e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 -3.1107938848435879e-03</internalNodes>
          <leafValues>
            2.6000756025314331e-01 -6.4885117113590240e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 2.7388811111450195e-01</internalNodes>
          <leafValues>
            -3.6066062748432159e-02 4.5503434538841248e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 -4.0643615648150444e-03</internalNodes>
          <leafValues>
            2.0094512403011322e-01 -8.5297971963882446e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 2.6177422842010856e-04</internalNodes>
          <leafValues>
            7.5915798544883728e-02 -2.1933822333812714e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 6.9329468533396721e-03</internalNodes>
          <leafValues>
            -8.0886177718639374e-02 2.3879463970661163e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 -8.4456220269203186e-02</internalNodes>
          <leafValues>
            -6.5452140569686890e-01 2.6777753606438637e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 -2.8123015537858009e-02</internalNodes>
          <leafValues>
            3.3436927199363708e-01 -5.1267419010400772e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 226 -5.6863166391849518e-03</internalNodes>
          <leafValues>
            1.2944605946540833e-01 -1.2492024153470993e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 227 -1.0021758498623967e-03</internalNodes>
          <leafValues>
            1.6613338887691498e-01 -1.0350807756185532e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 -1.7188338097184896e-03</internalNodes>
          <leafValues>
            -3.9628902077674866e-01 4.3601427227258682e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.5113658905029297e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 229 8.5165593773126602e-03</internalNodes>
          <leafValues>
            -2.0758612453937531e-01 4.6521970629692078e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 7.2264699265360832e-03</internalNodes>
          <leafValues>
            -2.0138880610466003e-01 2.8284877538681030e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 231 -6.5294098854064941e-01</internalNodes>
          <leafValues>
            7.2561305761337280e-01 -5.5156052112579346e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 -4.4863224029541016e-03</internalNodes>
          <leafValues>
            2.9864057898521423e-01 -1.2093348801136017e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 -7.3148682713508606e-04</internalNodes>
          <leafValues>
            1.4891123771667480e-01 -2.9970714449882507e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 4.4316127896308899e-03</internalNodes>
          <leafValues>
            8.2574799656867981e-02 -3.7184134125709534e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 2.7818745002150536e-03</internalNodes>
          <leafValues>
            -8.9438386261463165e-02 3.5566198825836182e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 -2.8637957293540239e-03</internalNodes>
          <leafValues>
            2.4339403212070465e-01 -1.7268805205821991e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 -1.7942269332706928e-03</internalNodes>
          <leafValues>
            -4.0363708138465881e-01 8.4935523569583893e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 238 4.0129674598574638e-03</internalNodes>
          <leafValues>
            -1.0669680684804916e-01 2.8581634163856506e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 -1.9709297921508551e-03</internalNodes>
          <leafValues>
            3.2795751094818115e-01 -8.0561146140098572e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 -5.3120870143175125e-04</internalNodes>
          <leafValues>
            1.2936854362487793e-01 -1.9759088754653931e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 4.3832290917634964e-02</internalNodes>
          <leafValues>
            -6.9326184689998627e-02 4.1359630227088928e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 -5.4281756281852722e-02</internalNodes>
          <leafValues>
            -5.0648510456085205e-01 5.7826906442642212e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 243 -4.3436428532004356e-03</internalNodes>
          <leafValues>
            2.1707876026630402e-01 -1.2057720869779587e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 6.5258797258138657e-03</internalNodes>
          <leafValues>
            -1.0260290652513504e-01 2.1504218876361847e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 1.9482517614960670e-02</internalNodes>
          <leafValues>
            4.9070637673139572e-02 -4.8035800457000732e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 -1.5458565903827548e-03</internalNodes>
          <leafValues>
            1.5860299766063690e-01 -1.4004504680633545e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 247 -7.7613033354282379e-03</internalNodes>
          <leafValues>
            2.7668336033821106e-01 -8.7490558624267578e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 248 -6.5853667911142111e-04</internalNodes>
          <leafValues>
            1.7617316544055939e-01 -1.5174223482608795e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 2.1862245630472898e-03</internalNodes>
          <leafValues>
            -1.0002911090850830e-01 2.5140017271041870e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 250 -2.4398554116487503e-02</internalNodes>
          <leafValues>
            -5.4737579822540283e-01 4.8706572502851486e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 251 -6.0774241574108601e-03</internalNodes>
          <leafValues>
            2.1318913996219635e-01 -9.3592591583728790e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 -1.0706128086894751e-03</internalNodes>
          <leafValues>
            1.7911747097969055e-01 -1.1715412139892578e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 4.3523050844669342e-03</internalNodes>
          <leafValues>
            2.0160830020904541e-01 -1.1081424355506897e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 -5.7578263804316521e-03</internalNodes>
          <leafValues>
            1.7759057879447937e-01 -1.6935315728187561e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 3.5965401679277420e-02</internalNodes>
          <leafValues>
            3.5594195127487183e-02 -6.1170667409896851e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 1.3628039509057999e-02</internalNodes>
          <leafValues>
            -8.0525338649749756e-02 2.5250735878944397e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 256 -3.8587511517107487e-04</internalNodes>
          <leafValues>
            1.9040521979331970e-01 -1.1280181258916855e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 257 -1.0273049119859934e-03</internalNodes>
          <leafValues>
            -2.8017058968544006e-01 8.4704719483852386e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 8.9939287863671780e-04</internalNodes>
          <leafValues>
            1.0719263553619385e-01 -2.1970362961292267e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 4.6549791097640991e-01</internalNodes>
          <leafValues>
            -5.6749988347291946e-02 3.9941850304603577e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 260 -4.6204491518437862e-03</internalNodes>
          <leafValues>
            2.3705992102622986e-01 -9.1127216815948486e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 -1.8799727549776435e-03</internalNodes>
          <leafValues>
            1.7888031899929047e-01 -1.1365225166082382e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 5.4348733276128769e-02</internalNodes>
          <leafValues>
            2.5685120373964310e-02 -8.1814295053482056e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 -1.6698571853339672e-03</internalNodes>
          <leafValues>
            2.4523903429508209e-01 -8.8640533387660980e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 3.9517937693744898e-05</internalNodes>
          <leafValues>
            -2.3716627061367035e-01 9.4344764947891235e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 265 -2.2921394556760788e-02</internalNodes>
          <leafValues>
            2.7078416943550110e-01 -7.2247266769409180e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 266 -1.2261981610208750e-03</internalNodes>
          <leafValues>
            1.6738671064376831e-01 -1.0847456753253937e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 267 1.1685471981763840e-01</internalNodes>
          <leafValues>
            1.9586170092225075e-02 -8.9400833845138550e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 4.6421736478805542e-02</internalNodes>
          <leafValues>
            2.0312793552875519e-02 -6.9249325990676880e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 -2.4049137718975544e-03</internalNodes>
          <leafValues>
            2.0670104026794434e-01 -8.9941471815109253e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 270 -3.0387067818082869e-04</internalNodes>
          <leafValues>
            -1.9814540445804596e-01 1.0206112265586853e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 5.1802853122353554e-03</internalNodes>
          <leafValues>
            -7.5707197189331055e-02 2.5187453627586365e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 2.7702070772647858e-02</internalNodes>
          <leafValues>
            3.6913089454174042e-02 -5.4544347524642944e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 273 1.3998865149915218e-02</internalNodes>
          <leafValues>
            -5.4339241236448288e-02 3.3446121215820312e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 274 1.7905710265040398e-03</internalNodes>
          <leafValues>
            6.6456735134124756e-02 -2.9988554120063782e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 275 3.5484354943037033e-02</internalNodes>
          <leafValues>
            1.8535468727350235e-02 -8.6472684144973755e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 -1.8678497872315347e-04</internalNodes>
          <leafValues>
            9.7832091152667999e-02 -1.7830009758472443e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 1.7838949337601662e-02</internalNodes>
          <leafValues>
            -2.8050731867551804e-02 6.6796076297760010e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 -1.9044527411460876e-01</internalNodes>
          <leafValues>
            -8.1476485729217529e-01 2.3635454475879669e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 279 -2.9622116126120090e-03</internalNodes>
          <leafValues>
            2.3667664825916290e-01 -7.4817329645156860e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 -1.9399367272853851e-02</internalNodes>
          <leafValues>
            -5.9060662984848022e-01 3.1647548079490662e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 -3.7844516336917877e-03</internalNodes>
          <leafValues>
            -4.0136039257049561e-01 3.8085587322711945e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 282 -5.8929128572344780e-03</internalNodes>
          <leafValues>
            1.9477981328964233e-01 -8.8471867144107819e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 283 1.8481735140085220e-02</internalNodes>
          <leafValues>
            1.9253432750701904e-02 -8.4878307580947876e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 284 -1.7038149235304445e-04</internalNodes>
          <leafValues>
            8.1936538219451904e-02 -1.7660571634769440e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 285 3.3038607798516750e-03</internalNodes>
          <leafValues>
            7.9537056386470795e-02 -2.0232437551021576e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 286 -1.3608789071440697e-02</internalNodes>
          <leafValues>
            1.8412005901336670e-01 -9.8111577332019806e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 287 -1.4780501369386911e-03</internalNodes>
          <leafValues>
            1.8580535054206848e-01 -9.4222657382488251e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.6177086830139160e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 288 5.1716841757297516e-02</internalNodes>
          <leafValues>
            -1.9613501429557800e-01 4.6385049819946289e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 289 -4.0394023060798645e-02</internalNodes>
          <leafValues>
            4.4891324639320374e-01 -1.1396719515323639e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 290 3.3350766170769930e-04</internalNodes>
          <leafValues>
            1.2602643668651581e-01 -3.9682710170745850e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 291 1.4212385285645723e-03</internalNodes>
          <leafValues>
            -1.0161557793617249e-01 2.9269850254058838e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 292 -4.2951116338372231e-03</internalNodes>
          <leafValues>
            -3.4764483571052551e-01 8.2647435367107391e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 293 2.5116221513599157e-03</internalNodes>
          <leafValues>
            -7.5993932783603668e-02 3.5301971435546875e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 294 -4.1697667911648750e-03</internalNodes>
          <leafValues>
            2.4796552956104279e-01 -1.3162380456924438e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 295 -3.7270549684762955e-02</internalNodes>
          <leafValues>
            -5.9174305200576782e-01 4.0765341371297836e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 296 3.5911402665078640e-03</internalNodes>
          <leafValues>
            -1.0813537240028381e-01 2.0480978488922119e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 296 -4.7974428161978722e-03</internalNodes>
          <leafValues>
            2.4767854809761047e-01 -1.1462184786796570e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 297 1.3267195224761963e-01</internalNodes>
          <leafValues>
            3.7025813013315201e-02 -6.7074084281921387e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 298 4.2104996740818024e-02</internalNodes>
          <leafValues>
            4.3861974030733109e-02 -4.9467417597770691e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 299 -2.4185465648770332e-02</internalNodes>
          <leafValues>
            2.3849475383758545e-01 -8.4275908768177032e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 300 -4.2596063576638699e-04</internalNodes>
          <leafValues>
            1.2540122866630554e-01 -2.1976158022880554e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 301 -3.1241050455719233e-03</internalNodes>
          <leafValues>
            1.6261216998100281e-01 -1.3241952657699585e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 302 3.4704883582890034e-03</internalNodes>
          <leafValues>
            -8.4967344999313354e-02 3.1360754370689392e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 303 -1.1927254498004913e-02</internalNodes>
          <leafValues>
            1.5509086847305298e-01 -1.3480556011199951e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 304 -6.7145764827728271e-02</internalNodes>
          <leafValues>
            -5.6055158376693726e-01 3.3386003226041794e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 305 -3.0469497665762901e-02</internalNodes>
          <leafValues>
            -6.5854132175445557e-01 2.5116441771388054e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 -3.9050943451002240e-04</internalNodes>
          <leafValues>
            1.7385745048522949e-01 -1.0906492918729782e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 307 -5.2741426770808175e-05</internalNodes>
          <leafValues>
            1.7201377451419830e-01 -1.0839051753282547e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 308 -2.2464641369879246e-03</internalNodes>
          <leafValues>
            1.3136737048625946e-01 -1.6502609848976135e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 309 -9.5627008704468608e-04</internalNodes>
          <leafValues>
            1.6048488020896912e-01 -1.2179168313741684e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 310 3.5439389944076538e-01</internalNodes>
          <leafValues>
            -4.8980280756950378e-02 4.1368743777275085e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 311 -3.6773786414414644e-03</internalNodes>
          <leafValues>
            -2.6509344577789307e-01 8.4767639636993408e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 312 1.2884807586669922e-01</internalNodes>
          <leafValues>
            -3.2563403248786926e-02 5.9109133481979370e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 313 -3.4090853296220303e-03</internalNodes>
          <leafValues>
            2.8967830538749695e-01 -5.3673110902309418e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 314 -2.2723166272044182e-02</internalNodes>
          <leafValues>
            -6.1629122495651245e-01 2.8752619400620461e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 315 1.9894738215953112e-04</internalNodes>
          <leafValues>
            1.1390464752912521e-01 -1.4655950665473938e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 316 1.6490176785737276e-03</internalNodes>
          <leafValues>
            -5.4539922624826431e-02 3.5970869660377502e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 317 3.9172712713479996e-03</internalNodes>
          <leafValues>
            2.7131125330924988e-02 -6.9848126173019409e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 318 -2.8342843055725098e-02</internalNodes>
          <leafValues>
            2.4981021881103516e-01 -8.0785013735294342e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 319 4.4820923358201981e-03</internalNodes>
          <leafValues>
            -5.0564903765916824e-02 3.4586644172668457e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 320 5.4889013990759850e-03</internalNodes>
          <leafValues>
            -3.0974872410297394e-02 5.4853552579879761e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 321 3.0715519096702337e-04</internalNodes>
          <leafValues>
            6.9922186434268951e-02 -2.9594281315803528e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 322 -8.0033145844936371e-02</internalNodes>
          <leafValues>
            1.4935396611690521e-01 -1.0055816918611526e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 323 -5.7879963424056768e-04</internalNodes>
          <leafValues>
            1.5351115167140961e-01 -1.1705730855464935e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 324 -1.6252510249614716e-02</internalNodes>
          <leafValues>
            -4.5650920271873474e-01 4.1137427091598511e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 325 8.5193440318107605e-03</internalNodes>
          <leafValues>
            -4.0565174072980881e-02 4.4873532652854919e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 326 -1.4648488722741604e-03</internalNodes>
          <leafValues>
            1.8360017240047455e-01 -9.5960818231105804e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 327 -4.2537576518952847e-05</internalNodes>
          <leafValues>
            1.0174763947725296e-01 -1.6572189331054688e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 328 -4.9597424268722534e-01</internalNodes>
          <leafValues>
            9.4708573818206787e-01 -1.8337160348892212e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 329 1.3769911602139473e-02</internalNodes>
          <leafValues>
            -3.6039404571056366e-02 3.9873608946800232e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 330 -7.3750810697674751e-03</internalNodes>
          <leafValues>
            -3.0674660205841064e-01 6.8995431065559387e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 331 3.6648814566433430e-03</internalNodes>
          <leafValues>
            -9.3416348099708557e-02 1.9798240065574646e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 332 -1.2025443837046623e-02</internalNodes>
          <leafValues>
            -7.6383256912231445e-01 2.3770555853843689e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 333 -3.4527666866779327e-03</internalNodes>
          <leafValues>
            2.2173756361007690e-01 -6.7853398621082306e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 334 4.9991421401500702e-02</internalNodes>
          <leafValues>
            3.8382742553949356e-02 -4.2278033494949341e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 335 -1.1224270565435290e-04</internalNodes>
          <leafValues>
            7.8149452805519104e-02 -1.9699285924434662e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 336 -8.0178752541542053e-03</internalNodes>
          <leafValues>
            1.3119225203990936e-01 -1.0919913649559021e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 337 -7.8201023861765862e-03</internalNodes>
          <leafValues>
            1.6846658289432526e-01 -8.9544877409934998e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 337 1.0685990564525127e-02</internalNodes>
          <leafValues>
            -9.2763938009738922e-02 1.7322735488414764e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 338 -2.4964712793007493e-04</internalNodes>
          <leafValues>
            1.1284952610731125e-01 -1.1410303413867950e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 339 4.1812963783740997e-02</internalNodes>
          <leafValues>
            -6.0412205755710602e-02 3.0806776881217957e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 340 -1.0142825776711106e-03</internalNodes>
          <leafValues>
            -2.3089429736137390e-01 6.3255138695240021e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 341 -1.4957924140617251e-03</internalNodes>
          <leafValues>
            1.8780763447284698e-01 -7.7620692551136017e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 342 6.0276791453361511e-02</internalNodes>
          <leafValues>
            2.1593542769551277e-02 -6.4066010713577271e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 343 1.7238759901374578e-03</internalNodes>
          <leafValues>
            -8.8041320443153381e-02 1.5067407488822937e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 344 -9.3607269227504730e-03</internalNodes>
          <leafValues>
            -6.6489505767822266e-01 1.9464647397398949e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 345 1.1046704836189747e-02</internalNodes>
          <leafValues>
            -2.4373415857553482e-02 5.9859085083007812e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.3005225658416748e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 346 4.7678858041763306e-02</internalNodes>
          <leafValues>
            -1.7364919185638428e-01 4.5800662040710449e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 347 -1.1222630739212036e-02</internalNodes>
          <leafValues>
            2.9855945706367493e-01 -1.5468654036521912e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 -7.9434260260313749e-04</internalNodes>
          <leafValues>
            1.0722833126783371e-01 -3.2171508669853210e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 349 4.1458299383521080e-03</internalNodes>
          <leafValues>
            -8.2144126296043396e-02 3.4937456250190735e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 350 -6.7486912012100220e-01</internalNodes>
          <leafValues>
            6.4502322673797607e-01 -4.3962195515632629e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 351 -3.0358400195837021e-02</internalNodes>
          <leafValues>
            -6.0642194747924805e-01 5.8141432702541351e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 352 -2.7999714948236942e-03</internalNodes>
          <leafValues>
            3.7063777446746826e-01 -7.5454927980899811e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 353 6.7179724574089050e-02</internalNodes>
          <leafValues>
            5.6426580995321274e-02 -3.9472821354866028e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 354 4.6802902221679688e-01</internalNodes>
          <leafValues>
            -5.2349064499139786e-02 4.7244340181350708e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 355 -3.6787479184567928e-03</internalNodes>
          <leafValues>
            3.3954033255577087e-01 -6.2810629606246948e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 356 3.7097763270139694e-02</internalNodes>
          <leafValues>
            4.9047086387872696e-02 -4.5210343599319458e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 357 -5.5894728749990463e-02</internalNodes>
          <leafValues>
            -4.6343919634819031e-01 3.9875131100416183e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 358 -1.0775359347462654e-02</internalNodes>
          <leafValues>
            3.1081119179725647e-01 -1.0736712813377380e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 359 -8.3464343333616853e-04</internalNodes>
          <leafValues>
            1.1473252624273300e-01 -1.9347278773784637e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 360 -1.1010069865733385e-03</internalNodes>
          <leafValues>
            1.7445355653762817e-01 -1.2776710093021393e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 361 5.5757079273462296e-02</internalNodes>
          <leafValues>
            3.4996457397937775e-02 -5.8390378952026367e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 362 9.3095432966947556e-03</internalNodes>
          <leafValues>
            -8.0451160669326782e-02 2.5663250684738159e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 363 -1.1850565671920776e-02</internalNodes>
          <leafValues>
            2.0091137290000916e-01 -1.0018236190080643e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 364 7.6219150796532631e-03</internalNodes>
          <leafValues>
            -5.4823383688926697e-02 3.4324443340301514e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 365 6.7952331155538559e-03</internalNodes>
          <leafValues>
            7.5128778815269470e-02 -2.5367543101310730e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 366 -1.5245020622387528e-03</internalNodes>
          <leafValues>
            -3.0395132303237915e-01 7.8989669680595398e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 367 1.6375668346881866e-02</internalNodes>
          <leafValues>
            -5.6889008730649948e-02 3.4747350215911865e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 368 -1.8454427481628954e-04</internalNodes>
          <leafValues>
            1.2212083488702774e-01 -1.6516049206256866e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 369 -1.5760272741317749e-02</internalNodes>
          <leafValues>
            -4.2654922604560852e-01 4.1407171636819839e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 370 -3.4483647905290127e-03</internalNodes>
          <leafValues>
            2.2115190327167511e-01 -9.0171068906784058e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 371 -7.6140956953167915e-03</internalNodes>
          <leafValues>
            3.7581142783164978e-01 -4.8655927181243896e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 372 5.3390633314847946e-02</internalNodes>
          <leafValues>
            4.3665032833814621e-02 -4.4874924421310425e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 373 -1.6511732246726751e-03</internalNodes>
          <leafValues>
            2.1811357140541077e-01 -8.5912376642227173e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 374 -2.3907810827950016e-05</internalNodes>
          <leafValues>
            8.9353032410144806e-02 -2.1328522264957428e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 375 -1.7387393862009048e-02</internalNodes>
          <leafValues>
            2.7194610238075256e-01 -7.1168079972267151e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 376 -2.6490304619073868e-02</internalNodes>
          <leafValues>
            -6.0839694738388062e-01 2.9422679916024208e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 377 -2.1774196997284889e-02</internalNodes>
          <leafValues>
            -6.7960691452026367e-01 1.8364390358328819e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 -6.0049002058804035e-03</internalNodes>
          <leafValues>
            1.5879194438457489e-01 -9.4953916966915131e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 378 5.4511410417035222e-04</internalNodes>
          <leafValues>
            7.1520224213600159e-02 -2.2989208996295929e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 379 -3.9770605508238077e-04</internalNodes>
          <leafValues>
            1.7111708223819733e-01 -1.0305435955524445e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 380 2.5922739878296852e-03</internalNodes>
          <leafValues>
            -5.4034262895584106e-02 2.8430277109146118e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 381 2.6750260076369159e-05</internalNodes>
          <leafValues>
            -2.0058149099349976e-01 7.4460335075855255e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 382 -4.8788776621222496e-03</internalNodes>
          <leafValues>
            2.3877863585948944e-01 -6.7199863493442535e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 383 2.1200401242822409e-03</internalNodes>
          <leafValues>
            1.1982902139425278e-01 -1.2238586694002151e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 384 4.1843233630061150e-03</internalNodes>
          <leafValues>
            -6.5297558903694153e-02 2.9116714000701904e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 385 -8.8369827717542648e-03</internalNodes>
          <leafValues>
            -4.3093383312225342e-01 3.9277896285057068e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 386 3.8531965017318726e-01</internalNodes>
          <leafValues>
            -2.4745477363467216e-02 6.4501678943634033e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 387 -1.2292105238884687e-03</internalNodes>
          <leafValues>
            1.0005962848663330e-01 -1.5440015494823456e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 388 -6.5962178632616997e-04</internalNodes>
          <leafValues>
            1.5217576920986176e-01 -9.0046040713787079e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 389 -2.0389366149902344e-01</internalNodes>
          <leafValues>
            -7.7234542369842529e-01 2.0615659654140472e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 390 -1.0268267989158630e-01</internalNodes>
          <leafValues>
            -5.6465983390808105e-01 2.1220294758677483e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 391 8.4485877305269241e-03</internalNodes>
          <leafValues>
            -7.1287490427494049e-02 2.1935658156871796e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -9.9950563162565231e-03</internalNodes>
          <leafValues>
            1.9120578467845917e-01 -8.1168822944164276e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 392 9.0752154588699341e-02</internalNodes>
          <leafValues>
            2.6637876406311989e-02 -5.8625179529190063e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 393 5.5268779397010803e-04</internalNodes>
          <leafValues>
            -1.2317898124456406e-01 1.1567945033311844e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 394 4.6257099509239197e-01</internalNodes>
          <leafValues>
            -2.1349569782614708e-02 6.4707225561141968e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 395 -9.1842114925384521e-03</internalNodes>
          <leafValues>
            2.4726121127605438e-01 -5.6081723421812057e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 396 -4.0692696347832680e-04</internalNodes>
          <leafValues>
            1.4220765233039856e-01 -1.3264010846614838e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 397 -1.8157593905925751e-02</internalNodes>
          <leafValues>
            -4.2164629697799683e-01 3.3965107053518295e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 1.6797274351119995e-02</internalNodes>
          <leafValues>
            -6.5608389675617218e-02 2.1324719488620758e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 398 -1.0122642852365971e-02</internalNodes>
          <leafValues>
            2.5934341549873352e-01 -5.6873120367527008e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 399 -9.8407920449972153e-03</internalNodes>
          <leafValues>
            -4.2172345519065857e-01 3.5656869411468506e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 400 5.5140137672424316e-02</internalNodes>
          <leafValues>
            1.9114719703793526e-02 -6.6364723443984985e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 401 2.1332077682018280e-02</internalNodes>
          <leafValues>
            1.3914684765040874e-02 -7.6587343215942383e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 402 1.9356339471414685e-03</internalNodes>
          <leafValues>
            -6.3162460923194885e-02 2.1172042191028595e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.4352930784225464e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 403 9.4864564016461372e-03</internalNodes>
          <leafValues>
            -2.0710578560829163e-01 4.3759858608245850e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 289 -4.0389657020568848e-02</internalNodes>
          <leafValues>
            4.9729135632514954e-01 -1.2567523121833801e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 404 -1.2190593406558037e-03</internalNodes>
          <leafValues>
            1.6849547624588013e-01 -2.5687262415885925e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 405 7.7948151156306267e-03</internalNodes>
          <leafValues>
            -1.2184170633554459e-01 2.6539924740791321e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 406 1.0957108810544014e-02</internalNodes>
          <leafValues>
            -1.3666521012783051e-01 2.9401707649230957e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 407 9.0076196938753128e-03</internalNodes>
          <leafValues>
            5.2596893161535263e-02 -5.1008898019790649e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 408 -2.1875207312405109e-03</internalNodes>
          <leafValues>
            3.7026095390319824e-01 -6.8899847567081451e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 409 -2.8933647554367781e-03</internalNodes>
          <leafValues>
            3.0737128853797913e-01 -8.3899162709712982e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 410 -8.7561493273824453e-04</internalNodes>
          <leafValues>
            -3.4766909480094910e-01 7.0776060223579407e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 411 8.3526391535997391e-03</internalNodes>
          <leafValues>
            -6.3538365066051483e-02 3.2374331355094910e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 412 -2.6556474040262401e-05</internalNodes>
          <leafValues>
            1.8096114695072174e-01 -1.4756205677986145e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 413 -1.9396498799324036e-02</internalNodes>
          <leafValues>
            2.9503998160362244e-01 -7.4635013937950134e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 414 -1.8829955661203712e-04</internalNodes>
          <leafValues>
            1.1342426389455795e-01 -2.1521407365798950e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 415 -1.3080991804599762e-02</internalNodes>
          <leafValues>
            -8.1134653091430664e-01 2.5901034474372864e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 416 -5.6872016284614801e-04</internalNodes>
          <leafValues>
            1.9567267596721649e-01 -1.1672360450029373e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 416 1.2897057458758354e-03</internalNodes>
          <leafValues>
            -1.0181398689746857e-01 2.3198994994163513e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 417 6.4769417047500610e-02</internalNodes>
          <leafValues>
            3.7422928959131241e-02 -5.6328505277633667e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 418 2.3439498618245125e-02</internalNodes>
          <leafValues>
            3.4527108073234558e-02 -5.2078515291213989e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 419 -1.6057808697223663e-01</internalNodes>
          <leafValues>
            4.1931813955307007e-01 -4.6961367130279541e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 420 -8.5623823106288910e-03</internalNodes>
          <leafValues>
            2.3016960918903351e-01 -8.1882327795028687e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 421 -7.1425607893615961e-04</internalNodes>
          <leafValues>
            -2.8237050771713257e-01 7.5741097331047058e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 422 -1.0797388385981321e-03</internalNodes>
          <leafValues>
            1.5021499991416931e-01 -1.2228974699974060e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 423 2.0265601575374603e-02</internalNodes>
          <leafValues>
            3.6992866545915604e-02 -4.8099651932716370e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 424 2.8464873321354389e-03</internalNodes>
          <leafValues>
            -7.5846731662750244e-02 2.3923462629318237e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 425 3.1454317271709442e-02</internalNodes>
          <leafValues>
            1.4247782528400421e-01 -1.3983561098575592e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 426 3.4112358093261719e-01</internalNodes>
          <leafValues>
            -4.0979422628879547e-02 4.6738788485527039e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 427 3.7787556648254395e-03</internalNodes>
          <leafValues>
            -5.3377449512481689e-02 3.3715534210205078e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 428 -1.1612769216299057e-01</internalNodes>
          <leafValues>
            1.7539884150028229e-01 -9.5185868442058563e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 429 -6.0121313435956836e-04</internalNodes>
          <leafValues>
            1.9364766776561737e-01 -9.7946591675281525e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 430 -9.8053307738155127e-04</internalNodes>
          <leafValues>
            1.4349019527435303e-01 -1.1914227902889252e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 431 -8.4940646775066853e-04</internalNodes>
          <leafValues>
            1.6911482810974121e-01 -1.0927502065896988e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 432 -1.2918908149003983e-02</internalNodes>
          <leafValues>
            -8.0413204431533813e-01 2.1032072603702545e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 433 1.5301330713555217e-03</internalNodes>
          <leafValues>
            -9.6035324037075043e-02 1.6900648176670074e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 434 -1.1159138754010201e-02</internalNodes>
          <leafValues>
            -5.1877677440643311e-01 3.1637333333492279e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 435 4.7676801681518555e-02</internalNodes>
          <leafValues>
            1.5310808084905148e-02 -8.0919092893600464e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 436 -1.2652202276512980e-03</internalNodes>
          <leafValues>
            1.2620230019092560e-01 -1.2615643441677094e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 437 2.0438753999769688e-03</internalNodes>
          <leafValues>
            8.3483338356018066e-02 -1.9305057823657990e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 438 -6.7241245415061712e-04</internalNodes>
          <leafValues>
            -2.3735994100570679e-01 6.5587133169174194e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 439 1.7850894480943680e-02</internalNodes>
          <leafValues>
            -5.1285542547702789e-02 2.8860872983932495e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 440 3.1088050454854965e-02</internalNodes>
          <leafValues>
            -4.6320229768753052e-02 3.4356132149696350e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 441 1.1564536020159721e-02</internalNodes>
          <leafValues>
            -2.3962497711181641e-02 5.8630216121673584e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 442 -4.0290057659149170e-03</internalNodes>
          <leafValues>
            1.6199761629104614e-01 -8.2752771675586700e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 443 -1.5793301165103912e-02</internalNodes>
          <leafValues>
            1.8663285672664642e-01 -7.5024925172328949e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 444 -3.3094896934926510e-03</internalNodes>
          <leafValues>
            -5.8439081907272339e-01 2.5637920945882797e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 445 -1.4427553396672010e-03</internalNodes>
          <leafValues>
            9.2309370636940002e-02 -1.5568906068801880e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 446 3.8509808480739594e-02</internalNodes>
          <leafValues>
            2.8471088036894798e-02 -5.3593754768371582e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 447 1.7919187666848302e-03</internalNodes>
          <leafValues>
            -1.0106161981821060e-01 1.4848469197750092e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 442 8.9824404567480087e-03</internalNodes>
          <leafValues>
            -9.3841351568698883e-02 1.8336462974548340e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 448 8.4168575704097748e-03</internalNodes>
          <leafValues>
            2.5447765365242958e-02 -5.8401829004287720e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 449 -1.4629733050242066e-03</internalNodes>
          <leafValues>
            1.8311220407485962e-01 -7.2791539132595062e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 450 -2.6674354448914528e-03</internalNodes>
          <leafValues>
            1.1617234349250793e-01 -1.2372921407222748e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 451 -5.2435940597206354e-04</internalNodes>
          <leafValues>
            1.7928774654865265e-01 -7.7623039484024048e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 452 -1.4738909900188446e-02</internalNodes>
          <leafValues>
            -3.2700335979461670e-01 4.4423881918191910e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 453 -7.3180317878723145e-01</internalNodes>
          <leafValues>
            -5.2674746513366699e-01 2.2454692050814629e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 454 3.3906239271163940e-01</internalNodes>
          <leafValues>
            -2.0220560953021049e-02 6.9705224037170410e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 455 -1.3024499639868736e-02</internalNodes>
          <leafValues>
            -6.7458939552307129e-01 2.2289892658591270e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 456 -9.6103241667151451e-03</internalNodes>
          <leafValues>
            7.2440809011459351e-01 -2.1262176334857941e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 457 -2.1107213571667671e-02</internalNodes>
          <leafValues>
            -3.7200102210044861e-01 3.6416623741388321e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 458 -2.4180063046514988e-03</internalNodes>
          <leafValues>
            1.4488269388675690e-01 -8.9909657835960388e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 459 9.2195170000195503e-03</internalNodes>
          <leafValues>
            -6.1801642179489136e-02 2.4917349219322205e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.2198359966278076e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 460 5.6939101777970791e-03</internalNodes>
          <leafValues>
            -1.8423643708229065e-01 3.9928239583969116e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 461 -1.5681290999054909e-02</internalNodes>
          <leafValues>
            3.7732270359992981e-01 -1.2516742944717407e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 462 -3.7519955076277256e-03</internalNodes>
          <leafValues>
            1.7641744017601013e-01 -2.5134181976318359e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 463 -4.4885483384132385e-01</internalNodes>
          <leafValues>
            4.9839162826538086e-01 -5.9895619750022888e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 464 2.1177991293370724e-03</internalNodes>
          <leafValues>
            -8.1194728612899780e-02 4.1546100378036499e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 465 1.7645377665758133e-03</internalNodes>
          <leafValues>
            8.8597171008586884e-02 -3.7903678417205811e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 466 5.0137937068939209e-03</internalNodes>
          <leafValues>
            -9.8155647516250610e-02 2.4851025640964508e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 467 1.2657517800107598e-03</internalNodes>
          <leafValues>
            -1.2285560369491577e-01 2.1883629262447357e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 468 -1.7572172509972006e-05</internalNodes>
          <leafValues>
            1.8947504460811615e-01 -1.2078041583299637e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 469 -1.9202663097530603e-03</internalNodes>
          <leafValues>
            2.0606411993503571e-01 -1.7892859876155853e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 470 7.5983271002769470e-02</internalNodes>
          <leafValues>
            3.2170604914426804e-02 -6.9534116983413696e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 471 -6.1391564086079597e-03</internalNodes>
          <leafValues>
            4.5893472433090210e-01 -5.1492869853973389e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 472 -2.1104561164975166e-03</internalNodes>
          <leafValues>
            2.6538494229316711e-01 -8.1393554806709290e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 473 7.2347605600953102e-04</internalNodes>
          <leafValues>
            5.5265571922063828e-02 -3.6553084850311279e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 474 2.4691955186426640e-03</internalNodes>
          <leafValues>
            -6.7667625844478607e-02 3.2829830050468445e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 475 -6.0409503057599068e-03</internalNodes>
          <leafValues>
            1.5601314604282379e-01 -1.2934702634811401e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 476 -9.8529290407896042e-03</internalNodes>
          <leafValues>
            -4.3071037530899048e-01 5.0101231783628464e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 477 -3.1998610496520996e-01</internalNodes>
          <leafValues>
            -4.8449382185935974e-01 4.5786798000335693e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 478 -3.1139431521296501e-03</internalNodes>
          <leafValues>
            3.0374041199684143e-01 -7.1836337447166443e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 479 -2.4931512773036957e-02</internalNodes>
          <leafValues>
            -4.8576301336288452e-01 3.8736276328563690e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 480 1.7083257436752319e-01</internalNodes>
          <leafValues>
            3.0918033793568611e-02 -5.7618248462677002e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 5.3300322033464909e-03</internalNodes>
          <leafValues>
            -8.3632744848728180e-02 2.4597544968128204e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 481 -4.7800689935684204e-04</internalNodes>
          <leafValues>
            1.2673884630203247e-01 -1.3179995119571686e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 482 -2.6381905190646648e-03</internalNodes>
          <leafValues>
            3.7377232313156128e-01 -4.7300491482019424e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 483 4.1970826685428619e-02</internalNodes>
          <leafValues>
            2.3860957473516464e-02 -7.9214793443679810e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 484 -1.9876789301633835e-03</internalNodes>
          <leafValues>
            2.9398217797279358e-01 -5.9907045215368271e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 485 -2.2720710840076208e-03</internalNodes>
          <leafValues>
            2.0575082302093506e-01 -7.3614090681076050e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 486 5.6390392780303955e-01</internalNodes>
          <leafValues>
            -1.9398754462599754e-02 7.6800054311752319e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 487 1.5723668038845062e-02</internalNodes>
          <leafValues>
            3.8539845496416092e-02 -4.3975532054901123e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 488 -9.0365088544785976e-04</internalNodes>
          <leafValues>
            1.3443006575107574e-01 -1.1690104007720947e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 489 -1.3856957666575909e-03</internalNodes>
          <leafValues>
            -2.4285006523132324e-01 7.6343603432178497e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 490 1.4839453622698784e-02</internalNodes>
          <leafValues>
            -6.6703453660011292e-02 2.5939393043518066e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 491 4.7999955713748932e-02</internalNodes>
          <leafValues>
            2.3704480379819870e-02 -6.6015100479125977e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 492 7.9250093549489975e-03</internalNodes>
          <leafValues>
            -8.8393576443195343e-02 1.7541006207466125e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 493 5.6580727687105536e-04</internalNodes>
          <leafValues>
            7.1000814437866211e-02 -2.5410938262939453e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 494 6.1858114786446095e-03</internalNodes>
          <leafValues>
            -4.6437013894319534e-02 3.5694551467895508e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 495 -1.0336800478398800e-03</internalNodes>
          <leafValues>
            1.8151868879795074e-01 -9.6950277686119080e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 496 5.2426224946975708e-01</internalNodes>
          <leafValues>
            -4.7337435185909271e-02 3.9126044511795044e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 497 -1.6956873238086700e-02</internalNodes>
          <leafValues>
            -5.4054403305053711e-01 3.4673057496547699e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 498 -1.2728184228762984e-03</internalNodes>
          <leafValues>
            2.1512684226036072e-01 -7.3980107903480530e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 499 -2.0639976719394326e-04</internalNodes>
          <leafValues>
            1.3683098554611206e-01 -1.2402723729610443e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 500 1.4928288874216378e-04</internalNodes>
          <leafValues>
            -1.7585976421833038e-01 8.8833026587963104e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 501 1.0769178159534931e-02</internalNodes>
          <leafValues>
            -3.0083056539297104e-02 5.4566228389739990e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 502 2.3598052561283112e-02</internalNodes>
          <leafValues>
            -4.8620294779539108e-02 2.9827710986137390e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 503 1.2353851925581694e-03</internalNodes>
          <leafValues>
            5.0558790564537048e-02 -3.2290264964103699e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 504 -5.4667685180902481e-03</internalNodes>
          <leafValues>
            2.8009814023971558e-01 -5.2395142614841461e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 505 9.9125714041292667e-04</internalNodes>
          <leafValues>
            3.0092900618910789e-02 -5.1615005731582642e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 506 -2.3618198931217194e-02</internalNodes>
          <leafValues>
            -5.6608265638351440e-01 2.4428468197584152e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 507 7.9759601503610611e-03</internalNodes>
          <leafValues>
            -6.0111697763204575e-02 2.4895523488521576e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 508 -2.3113038390874863e-02</internalNodes>
          <leafValues>
            -5.5438214540481567e-01 2.4900261312723160e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 509 5.8379870653152466e-01</internalNodes>
          <leafValues>
            -4.7744847834110260e-02 4.3050920963287354e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 510 1.2655110098421574e-02</internalNodes>
          <leafValues>
            1.7787803709506989e-01 -9.6095800399780273e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 511 -1.8095804844051600e-03</internalNodes>
          <leafValues>
            1.0320334136486053e-01 -1.4383068680763245e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 512 8.0548062920570374e-02</internalNodes>
          <leafValues>
            2.4678915739059448e-02 -5.7183659076690674e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 513 6.4683213829994202e-02</internalNodes>
          <leafValues>
            1.9208157435059547e-02 -6.3609194755554199e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 514 -1.8632095307111740e-02</internalNodes>
          <leafValues>
            -5.4707145690917969e-01 2.2651653736829758e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 515 -7.4583785608410835e-03</internalNodes>
          <leafValues>
            2.8032284975051880e-01 -6.0133073478937149e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 516 -1.4415814075618982e-03</internalNodes>
          <leafValues>
            1.8838112056255341e-01 -6.8547487258911133e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 517 1.1969675542786717e-03</internalNodes>
          <leafValues>
            -4.6553675085306168e-02 2.7358835935592651e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 518 -1.2955170823261142e-03</internalNodes>
          <leafValues>
            -2.9402855038642883e-01 4.7599658370018005e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.2944507598876953e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 519 2.1938584744930267e-02</internalNodes>
          <leafValues>
            -1.7851036787033081e-01 3.7340199947357178e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 520 -3.4226864576339722e-02</internalNodes>
          <leafValues>
            4.1027170419692993e-01 -1.1887115240097046e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 521 2.5165569968521595e-03</internalNodes>
          <leafValues>
            -6.9489970803260803e-02 3.4703016281127930e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 522 -6.9466292858123779e-01</internalNodes>
          <leafValues>
            5.1102703809738159e-01 -5.1677264273166656e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 523 5.2049748599529266e-02</internalNodes>
          <leafValues>
            -1.4995856583118439e-01 1.8931645154953003e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 524 -5.3065773099660873e-03</internalNodes>
          <leafValues>
            3.7247529625892639e-01 -6.3721910119056702e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 525 2.9137831181287766e-02</internalNodes>
          <leafValues>
            6.5152600407600403e-02 -3.5937812924385071e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 526 -4.2789615690708160e-02</internalNodes>
          <leafValues>
            -5.2854472398757935e-01 4.1352003812789917e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 527 9.2910015955567360e-03</internalNodes>
          <leafValues>
            -1.1675547063350677e-01 2.1241359412670135e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 528 1.9198260270059109e-03</internalNodes>
          <leafValues>
            -5.4804217070341110e-02 4.0557351708412170e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 529 -1.4124470180831850e-04</internalNodes>
          <leafValues>
            9.5948830246925354e-02 -2.3904033005237579e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 530 -7.2509092278778553e-03</internalNodes>
          <leafValues>
            2.4282714724540710e-01 -8.8855050504207611e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 531 -4.1820629849098623e-04</internalNodes>
          <leafValues>
            -3.1509289145469666e-01 6.4138010144233704e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 532 -1.6183259431272745e-03</internalNodes>
          <leafValues>
            3.5868206620216370e-01 -5.4790493100881577e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 533 -4.1068522259593010e-03</internalNodes>
          <leafValues>
            3.1231269240379333e-01 -5.5270072072744370e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 534 6.3283927738666534e-04</internalNodes>
          <leafValues>
            5.3905952721834183e-02 -3.2279497385025024e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 535 -2.6529429014772177e-03</internalNodes>
          <leafValues>
            2.4722298979759216e-01 -6.7920386791229248e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 536 5.5700908415019512e-03</internalNodes>
          <leafValues>
            -6.6085241734981537e-02 2.5114509463310242e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 537 4.8652116209268570e-02</internalNodes>
          <leafValues>
            2.3861546069383621e-02 -7.3532253503799438e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 538 -3.4106993116438389e-03</internalNodes>
          <leafValues>
            2.0814931392669678e-01 -7.5892560184001923e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 539 4.2268744111061096e-01</internalNodes>
          <leafValues>
            -3.9295159280300140e-02 3.9146837592124939e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 540 -5.1500029861927032e-02</internalNodes>
          <leafValues>
            -5.6691431999206543e-01 3.1624861061573029e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 541 -5.0970306620001793e-03</internalNodes>
          <leafValues>
            -2.4296927452087402e-01 6.5507769584655762e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 542 -1.7524051945656538e-03</internalNodes>
          <leafValues>
            1.4375105500221252e-01 -1.1573725193738937e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 543 6.7170802503824234e-03</internalNodes>
          <leafValues>
            -7.4016809463500977e-02 2.8604647517204285e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 544 3.2706543803215027e-02</internalNodes>
          <leafValues>
            4.0124081075191498e-02 -4.7237348556518555e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 545 -7.0580616593360901e-02</internalNodes>
          <leafValues>
            -7.5414466857910156e-01 1.7727155238389969e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 546 -9.4577425625175238e-04</internalNodes>
          <leafValues>
            1.5474098920822144e-01 -9.1899074614048004e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 547 -1.3642020057886839e-03</internalNodes>
          <leafValues>
            2.2797274589538574e-01 -6.8758755922317505e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 548 3.4734373912215233e-03</internalNodes>
          <leafValues>
            7.4189916253089905e-02 -1.8462741374969482e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 549 2.4927044287323952e-03</internalNodes>
          <leafValues>
            -6.0180816799402237e-02 2.4087525904178619e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 550 3.2760265748947859e-03</internalNodes>
          <leafValues>
            1.2559081614017487e-01 -1.2275497615337372e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 551 2.7945125475525856e-04</internalNodes>
          <leafValues>
            1.5202453732490540e-01 -9.8271131515502930e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 552 -1.3654367066919804e-03</internalNodes>
          <leafValues>
            1.1367736011743546e-01 -1.8633835017681122e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 553 3.4826125949621201e-02</internalNodes>
          <leafValues>
            2.6777453720569611e-02 -5.1798397302627563e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 554 9.1294012963771820e-03</internalNodes>
          <leafValues>
            -4.5914374291896820e-02 3.3135133981704712e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 555 -5.7537006214261055e-03</internalNodes>
          <leafValues>
            1.8163603544235229e-01 -7.1171820163726807e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 556 9.3172409106045961e-04</internalNodes>
          <leafValues>
            -9.1164752840995789e-02 1.3473841547966003e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 557 -3.4719114191830158e-03</internalNodes>
          <leafValues>
            -2.7625542879104614e-01 5.7103328406810760e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 558 -6.4477701671421528e-03</internalNodes>
          <leafValues>
            2.5794556736946106e-01 -5.7075403630733490e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 559 -7.7759916894137859e-03</internalNodes>
          <leafValues>
            -3.9369079470634460e-01 4.0265925228595734e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 560 1.9244153518229723e-03</internalNodes>
          <leafValues>
            3.9823468774557114e-02 -3.0536368489265442e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 561 -8.1023965030908585e-03</internalNodes>
          <leafValues>
            2.1422551572322845e-01 -6.8171881139278412e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 562 9.4498563557863235e-03</internalNodes>
          <leafValues>
            1.5084584057331085e-01 -9.9808372557163239e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 563 9.1988081112504005e-03</internalNodes>
          <leafValues>
            -7.5480759143829346e-02 1.8273782730102539e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 564 1.5399819239974022e-02</internalNodes>
          <leafValues>
            2.2327326238155365e-02 -5.6507825851440430e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 565 -2.1448603365570307e-03</internalNodes>
          <leafValues>
            1.2615586817264557e-01 -1.0082086175680161e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 566 -1.4911249745637178e-03</internalNodes>
          <leafValues>
            1.4230610430240631e-01 -1.0715293884277344e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 567 -2.3038722574710846e-02</internalNodes>
          <leafValues>
            2.7552792429924011e-01 -4.5803509652614594e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 568 2.5015175924636424e-04</internalNodes>
          <leafValues>
            6.5479390323162079e-02 -2.1781408786773682e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 569 -6.9413278251886368e-03</internalNodes>
          <leafValues>
            1.7481420934200287e-01 -8.4340170025825500e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 570 2.8766819013981149e-05</internalNodes>
          <leafValues>
            -2.0194427669048309e-01 6.5914317965507507e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 569 3.7011546082794666e-03</internalNodes>
          <leafValues>
            -9.4181552529335022e-02 1.4673355221748352e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 571 1.3865770306438208e-03</internalNodes>
          <leafValues>
            -8.7828353047370911e-02 1.6857206821441650e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 572 -2.8515863232314587e-03</internalNodes>
          <leafValues>
            2.3585368692874908e-01 -6.3028268516063690e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 573 5.7153947651386261e-02</internalNodes>
          <leafValues>
            5.1214449107646942e-02 -2.6463657617568970e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 574 -1.2415916426107287e-03</internalNodes>
          <leafValues>
            1.4192737638950348e-01 -9.3954339623451233e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 575 2.9171478003263474e-02</internalNodes>
          <leafValues>
            2.3811848834156990e-02 -5.3542673587799072e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 576 -1.7070472240447998e-02</internalNodes>
          <leafValues>
            4.5975938439369202e-01 -2.7102136984467506e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 577 1.3772897422313690e-02</internalNodes>
          <leafValues>
            -4.9228053539991379e-02 2.3801094293594360e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.3807530403137207e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 578 2.6996357366442680e-02</internalNodes>
          <leafValues>
            -1.5579709410667419e-01 4.0262171626091003e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 579 -1.2778731063008308e-02</internalNodes>
          <leafValues>
            3.8279721140861511e-01 -1.1877303570508957e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 580 -2.9861833900213242e-04</internalNodes>
          <leafValues>
            1.1418148130178452e-01 -2.5707930326461792e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 581 1.5309786424040794e-02</internalNodes>
          <leafValues>
            -9.1336101293563843e-02 3.4962862730026245e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 582 1.6907590907067060e-03</internalNodes>
          <leafValues>
            -1.1230262368917465e-01 2.6298817992210388e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 583 -7.8684592153877020e-04</internalNodes>
          <leafValues>
            -3.6685886979103088e-01 8.1649452447891235e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 584 5.3569220006465912e-02</internalNodes>
          <leafValues>
            3.5177793353796005e-02 -6.1255651712417603e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 585 -5.5585252121090889e-03</internalNodes>
          <leafValues>
            4.7066333889961243e-01 -4.4675104320049286e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 586 5.3078003227710724e-02</internalNodes>
          <leafValues>
            5.7939734309911728e-02 -3.4672665596008301e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 587 -1.3525934191420674e-03</internalNodes>
          <leafValues>
            2.1436470746994019e-01 -8.8009200990200043e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 588 -6.1443587765097618e-04</internalNodes>
          <leafValues>
            1.2171766161918640e-01 -1.4476048946380615e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 589 -8.9916549623012543e-03</internalNodes>
          <leafValues>
            1.9267752766609192e-01 -1.0499560087919235e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 590 3.4107714891433716e-02</internalNodes>
          <leafValues>
            -8.8901482522487640e-02 2.3247954249382019e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 591 4.1638445691205561e-04</internalNodes>
          <leafValues>
            5.6945394724607468e-02 -3.1257221102714539e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 592 1.3478742912411690e-03</internalNodes>
          <leafValues>
            -7.8439369797706604e-02 2.1348370611667633e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 593 7.0561431348323822e-02</internalNodes>
          <leafValues>
            2.6502497494220734e-02 -6.8597602844238281e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 594 2.8793558478355408e-02</internalNodes>
          <leafValues>
            2.2011222317814827e-02 -6.1431705951690674e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 595 -5.5254683829843998e-03</internalNodes>
          <leafValues>
            1.8952830135822296e-01 -9.2929184436798096e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 596 -1.5246698167175055e-03</internalNodes>
          <leafValues>
            -4.2843779921531677e-01 3.9629254490137100e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 597 -6.4207557588815689e-03</internalNodes>
          <leafValues>
            2.1467900276184082e-01 -8.4147959947586060e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 598 -3.2010327558964491e-03</internalNodes>
          <leafValues>
            2.7337929606437683e-01 -6.1670660972595215e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 599 2.1581720560789108e-02</internalNodes>
          <leafValues>
            -3.5911679267883301e-02 4.2279225587844849e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 600 -1.3481832575052977e-03</internalNodes>
          <leafValues>
            1.5730640292167664e-01 -1.2813690304756165e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 601 3.6103557795286179e-03</internalNodes>
          <leafValues>
            1.3100793957710266e-01 -1.3524296879768372e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 602 -1.5043749008327723e-03</internalNodes>
          <leafValues>
            1.2698386609554291e-01 -1.4676007628440857e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 603 4.1363382339477539e-01</internalNodes>
          <leafValues>
            -4.2387455701828003e-02 4.4372254610061646e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 604 1.0770322754979134e-02</internalNodes>
          <leafValues>
            4.3225850909948349e-02 -3.7845426797866821e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 605 -2.2931220009922981e-03</internalNodes>
          <leafValues>
            2.7032077312469482e-01 -6.2491428107023239e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 606 4.6706169843673706e-02</internalNodes>
          <leafValues>
            2.4247836321592331e-02 -6.8010383844375610e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 607 -5.8063054457306862e-03</internalNodes>
          <leafValues>
            2.5553277134895325e-01 -6.3561610877513885e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 608 -8.2683227956295013e-02</internalNodes>
          <leafValues>
            -5.0168240070343018e-01 3.8827177137136459e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 609 3.4141407813876867e-03</internalNodes>
          <leafValues>
            -3.8221932947635651e-02 4.0394666790962219e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 610 5.9333723038434982e-04</internalNodes>
          <leafValues>
            -7.3665492236614227e-02 1.9620384275913239e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 611 -1.0424077045172453e-03</internalNodes>
          <leafValues>
            -5.1728409528732300e-01 3.0464049428701401e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 612 3.0726682394742966e-02</internalNodes>
          <leafValues>
            1.6273567453026772e-02 -7.4432045221328735e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 613 -2.3752084234729409e-04</internalNodes>
          <leafValues>
            7.9045623540878296e-02 -1.6948007047176361e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 614 1.1670307721942663e-03</internalNodes>
          <leafValues>
            1.9191184639930725e-01 -7.3641784489154816e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 615 -2.6584586501121521e-01</internalNodes>
          <leafValues>
            -5.6008261442184448e-01 2.8421377763152122e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 616 3.6824664473533630e-01</internalNodes>
          <leafValues>
            -4.6668320894241333e-02 3.4008350968360901e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 617 3.6773557076230645e-04</internalNodes>
          <leafValues>
            1.6830626130104065e-01 -9.3958541750907898e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 618 7.2334939613938332e-04</internalNodes>
          <leafValues>
            -1.6840858757495880e-01 9.9427446722984314e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 619 -2.8945617377758026e-03</internalNodes>
          <leafValues>
            1.1319775879383087e-01 -1.3929422199726105e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 620 -1.5912924427539110e-03</internalNodes>
          <leafValues>
            1.7713499069213867e-01 -8.2704514265060425e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 621 -1.2302941177040339e-03</internalNodes>
          <leafValues>
            1.8371638655662537e-01 -8.0756567418575287e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 622 2.5542723014950752e-02</internalNodes>
          <leafValues>
            2.5572272017598152e-02 -5.5767261981964111e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 623 9.8983204225078225e-05</internalNodes>
          <leafValues>
            6.2902837991714478e-02 -2.2995066642761230e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 624 3.0696090310811996e-02</internalNodes>
          <leafValues>
            2.8179490938782692e-02 -4.4105046987533569e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 625 1.4475166797637939e-01</internalNodes>
          <leafValues>
            1.7486125230789185e-02 -6.5868800878524780e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 626 1.2892672792077065e-02</internalNodes>
          <leafValues>
            -7.0640332996845245e-02 2.0314693450927734e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 627 -1.9511103630065918e-02</internalNodes>
          <leafValues>
            -7.7856594324111938e-01 1.8185196444392204e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 628 5.2191281318664551e-01</internalNodes>
          <leafValues>
            -3.5513199865818024e-02 4.0612408518791199e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 629 -9.9943596869707108e-03</internalNodes>
          <leafValues>
            4.4500079751014709e-01 -2.6410395279526711e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 630 -9.9846981465816498e-03</internalNodes>
          <leafValues>
            -3.3313959836959839e-01 4.5144967734813690e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 631 -8.6856470443308353e-04</internalNodes>
          <leafValues>
            1.6859126091003418e-01 -9.1727800667285919e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 632 -7.8918220242485404e-04</internalNodes>
          <leafValues>
            1.8534016609191895e-01 -7.2480149567127228e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 633 2.1752952598035336e-03</internalNodes>
          <leafValues>
            -6.1422094702720642e-02 1.9130438566207886e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 634 2.3464176803827286e-02</internalNodes>
          <leafValues>
            1.0313320159912109e-01 -1.3351657986640930e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 635 -2.1780976385343820e-04</internalNodes>
          <leafValues>
            1.6143546998500824e-01 -8.9477203786373138e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 636 -7.5206416845321655e-01</internalNodes>
          <leafValues>
            -6.1271530389785767e-01 2.0166365429759026e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 637 -2.9600989073514938e-03</internalNodes>
          <leafValues>
            -3.2467842102050781e-01 3.3980067819356918e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.2353054285049438e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 638 4.7638252377510071e-02</internalNodes>
          <leafValues>
            -2.0396141707897186e-01 4.4005918502807617e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 639 -4.1013240814208984e-02</internalNodes>
          <leafValues>
            4.3053051829338074e-01 -1.2583446502685547e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 640 1.8956332933157682e-03</internalNodes>
          <leafValues>
            -9.0513274073600769e-02 2.9654684662818909e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 641 1.3542184606194496e-02</internalNodes>
          <leafValues>
            -7.7213808894157410e-02 3.2878452539443970e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 642 1.7726384103298187e-03</internalNodes>
          <leafValues>
            6.6500067710876465e-02 -4.4401687383651733e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 643 2.5696300435811281e-03</internalNodes>
          <leafValues>
            -6.2811411917209625e-02 3.6544138193130493e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 644 -9.0728187933564186e-03</internalNodes>
          <leafValues>
            3.4592315554618835e-01 -5.2237499505281448e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 645 -8.0067198723554611e-05</internalNodes>
          <leafValues>
            8.9508876204490662e-02 -2.1222048997879028e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 646 -4.3830340728163719e-03</internalNodes>
          <leafValues>
            2.4132911860942841e-01 -7.9845115542411804e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 647 -6.4688245765864849e-04</internalNodes>
          <leafValues>
            1.6313280165195465e-01 -1.2598411738872528e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 648 -2.7431393042206764e-02</internalNodes>
          <leafValues>
            -4.8783507943153381e-01 4.1617229580879211e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 649 -5.6579289957880974e-03</internalNodes>
          <leafValues>
            2.0827141404151917e-01 -9.6644610166549683e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 650 -7.9083684831857681e-03</internalNodes>
          <leafValues>
            1.9245301187038422e-01 -1.0807035863399506e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 651 5.5664520710706711e-02</internalNodes>
          <leafValues>
            3.6897558718919754e-02 -6.2481659650802612e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 652 -4.2678341269493103e-03</internalNodes>
          <leafValues>
            1.7869046330451965e-01 -9.7054079174995422e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 653 1.6328972997143865e-03</internalNodes>
          <leafValues>
            -8.1987649202346802e-02 2.1874913573265076e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 654 7.9483044147491455e-01</internalNodes>
          <leafValues>
            -2.4235047399997711e-02 6.5858060121536255e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 655 -2.9571433551609516e-03</internalNodes>
          <leafValues>
            1.6520375013351440e-01 -1.2453240156173706e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 656 1.0715894168242812e-03</internalNodes>
          <leafValues>
            -7.4469700455665588e-02 2.2426722943782806e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 657 1.0404576361179352e-01</internalNodes>
          <leafValues>
            3.1650263816118240e-02 -5.7638406753540039e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 658 -6.2031857669353485e-03</internalNodes>
          <leafValues>
            -5.2039712667465210e-01 3.0622536316514015e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 659 -8.0971363931894302e-03</internalNodes>
          <leafValues>
            2.6940962672233582e-01 -6.3755527138710022e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 660 -1.7227038741111755e-02</internalNodes>
          <leafValues>
            -6.9300019741058350e-01 2.2612906992435455e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 661 6.7166483495384455e-04</internalNodes>
          <leafValues>
            -7.7920854091644287e-02 1.9185310602188110e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 654 -8.5771149396896362e-01</internalNodes>
          <leafValues>
            -6.1788320541381836e-01 2.4511737748980522e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 662 -5.2849752828478813e-03</internalNodes>
          <leafValues>
            2.9933637380599976e-01 -5.4806645959615707e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 663 -3.1283521093428135e-04</internalNodes>
          <leafValues>
            -2.9642528295516968e-01 5.9382468461990356e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 664 1.2941870372742414e-03</internalNodes>
          <leafValues>
            -7.7847912907600403e-02 1.8951076269149780e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 665 4.6693342737853527e-03</internalNodes>
          <leafValues>
            5.3320016711950302e-02 -2.7308678627014160e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 666 -6.9819192867726088e-04</internalNodes>
          <leafValues>
            1.8142594397068024e-01 -8.3910286426544189e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 667 -3.2688014209270477e-02</internalNodes>
          <leafValues>
            -5.0460785627365112e-01 3.1302478164434433e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 668 -3.0476190149784088e-02</internalNodes>
          <leafValues>
            3.0069214105606079e-01 -4.6125873923301697e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 669 1.3072440633550286e-03</internalNodes>
          <leafValues>
            -1.1141286045312881e-01 1.1704871803522110e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 670 1.4698848128318787e-02</internalNodes>
          <leafValues>
            -6.0747090727090836e-02 3.0511566996574402e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 671 7.2629452915862203e-05</internalNodes>
          <leafValues>
            8.7303616106510162e-02 -2.0997211337089539e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 672 -1.9985545077361166e-04</internalNodes>
          <leafValues>
            1.6621281206607819e-01 -1.0336931794881821e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 673 2.8069042600691319e-03</internalNodes>
          <leafValues>
            7.0013754069805145e-02 -2.2738040983676910e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 674 -1.2457670643925667e-02</internalNodes>
          <leafValues>
            -5.6382620334625244e-01 2.6101790368556976e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 675 -3.2791723497211933e-03</internalNodes>
          <leafValues>
            1.3448062539100647e-01 -9.9843375384807587e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 676 -7.3405876755714417e-02</internalNodes>
          <leafValues>
            -5.0057011842727661e-01 3.4950453788042068e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 677 -1.7705298960208893e-02</internalNodes>
          <leafValues>
            -4.1661983728408813e-01 2.9679533094167709e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 678 -1.4999549835920334e-02</internalNodes>
          <leafValues>
            3.9002358913421631e-01 -3.6061123013496399e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 679 3.3205308020114899e-02</internalNodes>
          <leafValues>
            1.7582876607775688e-02 -8.2464402914047241e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 680 3.5334959626197815e-02</internalNodes>
          <leafValues>
            2.6538938283920288e-02 -4.3438857793807983e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 681 -2.3192917928099632e-02</internalNodes>
          <leafValues>
            1.9215808808803558e-01 -7.0587478578090668e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 682 2.6044137775897980e-02</internalNodes>
          <leafValues>
            -6.8198233842849731e-02 2.0245684683322906e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 683 -2.5104597443714738e-04</internalNodes>
          <leafValues>
            1.3106879591941833e-01 -9.5959745347499847e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 684 -1.0474283248186111e-02</internalNodes>
          <leafValues>
            -8.1371384859085083e-01 1.5758119523525238e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 685 -2.6847978588193655e-03</internalNodes>
          <leafValues>
            1.6426588594913483e-01 -8.5125967860221863e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 686 -2.4236796889454126e-05</internalNodes>
          <leafValues>
            8.9377440512180328e-02 -1.7961952090263367e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 687 1.6278206021524966e-04</internalNodes>
          <leafValues>
            -1.0921433568000793e-01 1.2870875000953674e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 688 -5.3608551621437073e-02</internalNodes>
          <leafValues>
            -7.1827685832977295e-01 1.9124271348118782e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 689 -1.0073489975184202e-03</internalNodes>
          <leafValues>
            -2.7201518416404724e-01 4.3583836406469345e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 690 -1.1037836782634258e-02</internalNodes>
          <leafValues>
            6.1716574430465698e-01 -2.1913884207606316e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 691 4.6398796141147614e-02</internalNodes>
          <leafValues>
            3.8673155009746552e-02 -3.4830054640769958e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 683 1.5062127495184541e-03</internalNodes>
          <leafValues>
            -7.1789823472499847e-02 1.8089623749256134e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 692 -1.0985296219587326e-02</internalNodes>
          <leafValues>
            1.1428237706422806e-01 -9.7160778939723969e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 693 9.4682648777961731e-03</internalNodes>
          <leafValues>
            -5.7083740830421448e-02 2.8219795227050781e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 694 -4.2283663060516119e-04</internalNodes>
          <leafValues>
            1.4735782146453857e-01 -8.6022488772869110e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 695 1.1338979005813599e-02</internalNodes>
          <leafValues>
            -7.4807710945606232e-02 2.3152235150337219e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.1837476491928101e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 696 -1.1764571536332369e-03</internalNodes>
          <leafValues>
            1.8522085249423981e-01 -1.9576710462570190e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 522 -7.2787070274353027e-01</internalNodes>
          <leafValues>
            5.4612183570861816e-01 -5.9027474373579025e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 697 -3.1913571059703827e-02</internalNodes>
          <leafValues>
            3.5333079099655151e-01 -8.8168397545814514e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 -1.7239601584151387e-04</internalNodes>
          <leafValues>
            9.7154334187507629e-02 -3.1560227274894714e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 698 3.4037839621305466e-02</internalNodes>
          <leafValues>
            -1.2898701429367065e-01 2.5246196985244751e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 699 -2.8321184217929840e-03</internalNodes>
          <leafValues>
            1.7629002034664154e-01 -1.5109421312808990e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 700 -1.2556610628962517e-02</internalNodes>
          <leafValues>
            2.6671379804611206e-01 -7.8096419572830200e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 701 -1.3151296298019588e-04</internalNodes>
          <leafValues>
            9.8342753946781158e-02 -2.4109664559364319e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 702 -1.7348019406199455e-02</internalNodes>
          <leafValues>
            -3.0937951803207397e-01 6.6767536103725433e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 703 2.8837623540312052e-03</internalNodes>
          <leafValues>
            -7.1876905858516693e-02 2.7087005972862244e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 703 -1.3089915737509727e-03</internalNodes>
          <leafValues>
            2.1198378503322601e-01 -1.0077435523271561e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 704 4.1407649405300617e-03</internalNodes>
          <leafValues>
            7.2797313332557678e-02 -2.9561159014701843e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 705 -6.7539182491600513e-03</internalNodes>
          <leafValues>
            1.8614418804645538e-01 -9.7409561276435852e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 706 -1.4497374650090933e-03</internalNodes>
          <leafValues>
            1.5833607316017151e-01 -1.1677414923906326e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 707 1.4683064073324203e-02</internalNodes>
          <leafValues>
            2.8338158503174782e-02 -5.6219738721847534e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 708 8.1731304526329041e-03</internalNodes>
          <leafValues>
            -5.0129089504480362e-02 3.4605091810226440e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 709 1.3927055522799492e-02</internalNodes>
          <leafValues>
            -6.9794178009033203e-02 2.6762717962265015e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 710 -3.5337409935891628e-03</internalNodes>
          <leafValues>
            1.8838219344615936e-01 -8.7512500584125519e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 711 -4.1714262217283249e-02</internalNodes>
          <leafValues>
            -5.2104276418685913e-01 3.1332656741142273e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 712 -2.1091541275382042e-03</internalNodes>
          <leafValues>
            1.7113733291625977e-01 -8.8661208748817444e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 713 5.5945324897766113e-01</internalNodes>
          <leafValues>
            -2.1711111068725586e-02 6.5854060649871826e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 714 3.4727673977613449e-02</internalNodes>
          <leafValues>
            2.9503820464015007e-02 -6.3684904575347900e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 510 4.3954831361770630e-01</internalNodes>
          <leafValues>
            -3.5474020987749100e-02 4.7181162238121033e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 715 -1.5578763559460640e-03</internalNodes>
          <leafValues>
            1.4500465989112854e-01 -1.0350675135850906e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 716 2.1298371255397797e-02</internalNodes>
          <leafValues>
            1.3160534203052521e-01 -1.1299643665552139e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 717 1.2408457405399531e-04</internalNodes>
          <leafValues>
            1.0853314399719238e-01 -1.6974985599517822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 718 -2.6099197566509247e-03</internalNodes>
          <leafValues>
            3.5157534480094910e-01 -5.2139606326818466e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 719 5.5249506840482354e-04</internalNodes>
          <leafValues>
            6.4295820891857147e-02 -2.2206687927246094e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 720 -4.0555978193879128e-03</internalNodes>
          <leafValues>
            -1.6654300689697266e-01 8.8565483689308167e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 721 5.7976618409156799e-03</internalNodes>
          <leafValues>
            1.6404725611209869e-01 -9.0022645890712738e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 722 8.1563019193708897e-05</internalNodes>
          <leafValues>
            8.5462659597396851e-02 -1.8042609095573425e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 723 2.4280338548123837e-03</internalNodes>
          <leafValues>
            -4.7922004014253616e-02 3.1512635946273804e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 724 -1.2399917840957642e-01</internalNodes>
          <leafValues>
            -7.1105676889419556e-01 2.1563775837421417e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 725 1.5763110714033246e-03</internalNodes>
          <leafValues>
            -7.4270546436309814e-02 1.9702316820621490e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 726 -3.5755775868892670e-02</internalNodes>
          <leafValues>
            -5.4473870992660522e-01 2.6715261861681938e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 374 6.6369197156745940e-05</internalNodes>
          <leafValues>
            5.6177113205194473e-02 -2.2919349372386932e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 727 6.6676442511379719e-03</internalNodes>
          <leafValues>
            -6.5355598926544189e-02 2.1708144247531891e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 728 2.2335143294185400e-03</internalNodes>
          <leafValues>
            -7.8735582530498505e-02 1.7848382890224457e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 728 -1.5806087758392096e-03</internalNodes>
          <leafValues>
            1.5706531703472137e-01 -8.1941358745098114e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 729 -2.1446280181407928e-02</internalNodes>
          <leafValues>
            -7.5606006383895874e-01 1.7549050971865654e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 730 -1.6279285773634911e-03</internalNodes>
          <leafValues>
            -3.6702430248260498e-01 3.0551519244909286e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 731 4.0330330375581980e-04</internalNodes>
          <leafValues>
            -6.8521156907081604e-02 2.0246087014675140e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 732 -1.9188482314348221e-02</internalNodes>
          <leafValues>
            -4.7496327757835388e-01 2.5563193485140800e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 733 -3.3351001143455505e-01</internalNodes>
          <leafValues>
            7.0265966653823853e-01 -1.9737057387828827e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 734 -1.8234545364975929e-02</internalNodes>
          <leafValues>
            1.7958579957485199e-01 -6.9099470973014832e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 735 5.0861962139606476e-02</internalNodes>
          <leafValues>
            1.5419275499880314e-02 -8.7065935134887695e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 736 1.3052785769104958e-02</internalNodes>
          <leafValues>
            -5.3531084209680557e-02 2.7708724141120911e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 737 -4.9012934323400259e-04</internalNodes>
          <leafValues>
            -1.8913580477237701e-01 6.5358288586139679e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 738 1.0077945888042450e-02</internalNodes>
          <leafValues>
            1.1973860673606396e-02 -9.1177409887313843e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 739 1.0477813333272934e-01</internalNodes>
          <leafValues>
            1.1406172998249531e-02 -7.4139684438705444e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 740 -2.0369770936667919e-03</internalNodes>
          <leafValues>
            1.7414814233779907e-01 -6.6530749201774597e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 740 3.0881874263286591e-03</internalNodes>
          <leafValues>
            -6.1754792928695679e-02 2.1394029259681702e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 741 7.6546991476789117e-04</internalNodes>
          <leafValues>
            6.8461947143077850e-02 -1.6898927092552185e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 742 -1.4697317034006119e-02</internalNodes>
          <leafValues>
            -4.8476269841194153e-01 2.2907869890332222e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 743 -1.7473801271989942e-03</internalNodes>
          <leafValues>
            1.6067850589752197e-01 -6.9655850529670715e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 744 3.4839063882827759e-02</internalNodes>
          <leafValues>
            -7.5476571917533875e-02 1.7663289606571198e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 744 -5.7802547235041857e-04</internalNodes>
          <leafValues>
            1.4703784883022308e-01 -9.8850034177303314e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 745 -5.8097660075873137e-04</internalNodes>
          <leafValues>
            1.1113926023244858e-01 -1.4236284792423248e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 746 2.5227962061762810e-02</internalNodes>
          <leafValues>
            2.3999018594622612e-02 -4.7028762102127075e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 747 -1.2816775590181351e-02</internalNodes>
          <leafValues>
            1.7310874164104462e-01 -7.0213705301284790e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.4539980888366699e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 748 1.9606601446866989e-02</internalNodes>
          <leafValues>
            -1.3603812456130981e-01 3.7733370065689087e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 749 -1.7899598926305771e-02</internalNodes>
          <leafValues>
            4.2556235194206238e-01 -9.3323364853858948e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 750 8.4022078663110733e-03</internalNodes>
          <leafValues>
            -9.5916263759136200e-02 2.6763558387756348e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 751 1.6636833548545837e-02</internalNodes>
          <leafValues>
            -7.2575300931930542e-02 3.8524091243743896e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 752 5.8840669225901365e-04</internalNodes>
          <leafValues>
            -2.7770775556564331e-01 9.3067251145839691e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 753 -1.4300432521849871e-03</internalNodes>
          <leafValues>
            2.4768920242786407e-01 -7.4073873460292816e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 754 3.7969337427057326e-04</internalNodes>
          <leafValues>
            5.8088500052690506e-02 -3.3776247501373291e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 755 1.1552989017218351e-03</internalNodes>
          <leafValues>
            -7.5140133500099182e-02 2.3865130543708801e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 756 -1.4229794032871723e-03</internalNodes>
          <leafValues>
            -2.6094612479209900e-01 6.5304815769195557e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 757 -5.2142143249511719e-03</internalNodes>
          <leafValues>
            1.9031850993633270e-01 -8.7308920919895172e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 758 -2.0276993513107300e-02</internalNodes>
          <leafValues>
            1.6679839789867401e-01 -1.0585940629243851e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 759 -9.5509225502610207e-03</internalNodes>
          <leafValues>
            1.9411648809909821e-01 -1.0670694708824158e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 760 -6.2077501788735390e-03</internalNodes>
          <leafValues>
            -3.4161141514778137e-01 6.0336176306009293e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 761 3.1301200389862061e-01</internalNodes>
          <leafValues>
            -5.0689734518527985e-02 3.4537637233734131e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 762 1.1094873398542404e-01</internalNodes>
          <leafValues>
            2.9630441218614578e-02 -5.6476718187332153e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 763 -1.4394691213965416e-02</internalNodes>
          <leafValues>
            -3.7640574574470520e-01 3.7597030401229858e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 764 -5.2607771940529346e-03</internalNodes>
          <leafValues>
            2.9437288641929626e-01 -5.0601176917552948e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 765 4.9474127590656281e-02</internalNodes>
          <leafValues>
            3.2667744904756546e-02 -4.3407371640205383e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 766 -3.5534179769456387e-03</internalNodes>
          <leafValues>
            2.2027783095836639e-01 -7.6560616493225098e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 767 1.2204387458041310e-03</internalNodes>
          <leafValues>
            3.5071678459644318e-02 -4.2763295769691467e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 768 3.9803091436624527e-02</internalNodes>
          <leafValues>
            2.2207546979188919e-02 -5.8099347352981567e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 769 -1.3575804186984897e-03</internalNodes>
          <leafValues>
            2.3763039708137512e-01 -6.2375567853450775e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 770 -9.8819509730674326e-05</internalNodes>
          <leafValues>
            7.6922357082366943e-02 -1.6373242437839508e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 771 1.4496756717562675e-02</internalNodes>
          <leafValues>
            -3.2794557511806488e-02 4.2003828287124634e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 772 -6.8530221469700336e-03</internalNodes>
          <leafValues>
            -2.7455943822860718e-01 5.5463127791881561e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 773 -9.3883904628455639e-04</internalNodes>
          <leafValues>
            1.8281136453151703e-01 -7.1728549897670746e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 774 -1.5715800691395998e-03</internalNodes>
          <leafValues>
            1.8728530406951904e-01 -8.7891109287738800e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 775 -4.1114710271358490e-02</internalNodes>
          <leafValues>
            -6.7337208986282349e-01 1.8108814954757690e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 776 -5.9089285787194967e-04</internalNodes>
          <leafValues>
            1.4079350233078003e-01 -8.4572121500968933e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 777 -7.5417163316160440e-04</internalNodes>
          <leafValues>
            1.7116084694862366e-01 -6.7107804119586945e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 778 9.0353988343849778e-04</internalNodes>
          <leafValues>
            5.7826094329357147e-02 -2.2796778380870819e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 779 1.8322706455364823e-04</internalNodes>
          <leafValues>
            -1.8584457039833069e-01 6.4261414110660553e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 780 -1.4871917665004730e-03</internalNodes>
          <leafValues>
            1.5391007065773010e-01 -8.3522848784923553e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 781 -9.4531825743615627e-04</internalNodes>
          <leafValues>
            2.3847699165344238e-01 -6.2380436807870865e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 782 -2.7705226093530655e-02</internalNodes>
          <leafValues>
            -6.5394586324691772e-01 1.9258053973317146e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 783 2.8591908514499664e-02</internalNodes>
          <leafValues>
            -6.3205778598785400e-02 1.9086420536041260e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 784 5.4184207692742348e-03</internalNodes>
          <leafValues>
            -3.9266034960746765e-02 3.1930461525917053e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 785 -5.7581486180424690e-03</internalNodes>
          <leafValues>
            -3.2403200864791870e-01 3.7716004997491837e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 786 3.3494770526885986e-02</internalNodes>
          <leafValues>
            -5.2708338946104050e-02 2.4881814420223236e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 787 -1.4917372027412057e-04</internalNodes>
          <leafValues>
            8.7738923728466034e-02 -1.7140343785285950e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 788 9.6966642886400223e-03</internalNodes>
          <leafValues>
            1.9082054495811462e-01 -7.8083366155624390e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 789 -1.6716897953301668e-03</internalNodes>
          <leafValues>
            1.2478315085172653e-01 -1.0878539085388184e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 790 -7.4021541513502598e-04</internalNodes>
          <leafValues>
            1.8208248913288116e-01 -6.8720251321792603e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 791 -1.1733220890164375e-02</internalNodes>
          <leafValues>
            -2.6523235440254211e-01 4.9771104007959366e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 792 -2.5792093947529793e-04</internalNodes>
          <leafValues>
            -1.0868738591670990e-01 1.2630662322044373e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 793 5.0988909788429737e-04</internalNodes>
          <leafValues>
            4.7804307192564011e-02 -2.6754072308540344e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 794 -2.7585722273215652e-04</internalNodes>
          <leafValues>
            1.0363426804542542e-01 -1.1865612864494324e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 795 4.9845546483993530e-02</internalNodes>
          <leafValues>
            1.0706302523612976e-01 -1.1364369839429855e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 796 -3.4955297596752644e-03</internalNodes>
          <leafValues>
            1.3693308830261230e-01 -9.5380999147891998e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 797 -2.0621693693101406e-03</internalNodes>
          <leafValues>
            1.5706242620944977e-01 -8.0914475023746490e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 798 3.4934826195240021e-02</internalNodes>
          <leafValues>
            2.3302780464291573e-02 -4.9199509620666504e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 799 3.3018849790096283e-02</internalNodes>
          <leafValues>
            1.0834308341145515e-02 -8.3949285745620728e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 800 9.4125920441001654e-04</internalNodes>
          <leafValues>
            -5.5667582899332047e-02 1.9657221436500549e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 801 -1.1603580787777901e-02</internalNodes>
          <leafValues>
            1.6260756552219391e-01 -6.5914064645767212e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 802 3.4048017114400864e-03</internalNodes>
          <leafValues>
            3.5563025623559952e-02 -3.2441619038581848e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 803 7.4657872319221497e-03</internalNodes>
          <leafValues>
            2.8821649029850960e-02 -3.4572303295135498e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 804 -1.5351291513070464e-03</internalNodes>
          <leafValues>
            1.5004210174083710e-01 -7.4880637228488922e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 805 -2.6295956224203110e-02</internalNodes>
          <leafValues>
            -4.9450245499610901e-01 2.5129273533821106e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 806 7.1248956955969334e-03</internalNodes>
          <leafValues>
            -6.9557882845401764e-02 1.6493545472621918e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 807 3.1603060662746429e-02</internalNodes>
          <leafValues>
            3.6117535084486008e-02 -3.0546563863754272e-01</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          17 8 2 14 -1.</_>
        <_>
          17 15 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 6 7 -1.</_>
        <_>
          3 8 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 21 16 4 -1.</_>
        <_>
          17 21 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 14 6 -1.</_>
        <_>
          7 18 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 13 6 12 -1.</_>
        <_>
          13 17 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 8 12 -1.</_>
        <_>
          4 17 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 12 10 -1.</_>
        <_>
          4 4 4 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 9 8 12 -1.</_>
        <_>
          21 9 4 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 15 22 -1.</_>
        <_>
          9 2 5 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 16 1 -1.</_>
        <_>
          9 0 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 15 6 -1.</_>
        <_>
          15 9 5 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 6 6 4 -1.</_>
        <_>
          13 8 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 10 11 -1.</_>
        <_>
          15 12 5 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 7 2 -1.</_>
        <_>
          13 11 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 10 4 -1.</_>
        <_>
          2 16 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 20 22 -1.</_>
        <_>
          13 3 10 22 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 18 3 -1.</_>
        <_>
          15 0 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 24 9 -1.</_>
        <_>
          9 14 8 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 20 11 4 -1.</_>
        <_>
          7 22 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 15 12 -1.</_>
        <_>
          5 8 5 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 4 7 -1.</_>
        <_>
          5 4 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 9 4 3 -1.</_>
        <_>
          16 10 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 9 9 -1.</_>
        <_>
          19 5 3 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 23 18 2 -1.</_>
        <_>
          9 23 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 16 10 9 -1.</_>
        <_>
          9 19 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 17 20 -1.</_>
        <_>
          2 10 17 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 3 6 14 -1.</_>
        <_>
          19 3 3 7 2.</_>
        <_>
          22 10 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 10 2 -1.</_>
        <_>
          16 4 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 6 3 -1.</_>
        <_>
          5 14 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 14 14 -1.</_>
        <_>
          11 1 7 7 2.</_>
        <_>
          18 8 7 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 24 3 -1.</_>
        <_>
          8 9 8 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 9 21 -1.</_>
        <_>
          12 1 3 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 15 4 6 -1.</_>
        <_>
          12 17 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 12 10 -1.</_>
        <_>
          12 8 4 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 17 14 6 -1.</_>
        <_>
          9 20 14 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 18 15 -1.</_>
        <_>
          5 15 18 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 6 9 -1.</_>
        <_>
          11 7 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 18 4 -1.</_>
        <_>
          3 6 9 2 2.</_>
        <_>
          12 8 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 1 2 24 -1.</_>
        <_>
          22 1 1 24 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 6 22 -1.</_>
        <_>
          9 3 2 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 24 21 -1.</_>
        <_>
          9 9 8 7 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 2 4 16 -1.</_>
        <_>
          21 2 2 8 2.</_>
        <_>
          23 10 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 10 10 -1.</_>
        <_>
          12 15 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 17 20 7 -1.</_>
        <_>
          14 17 10 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 1 3 -1.</_>
        <_>
          9 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 6 18 -1.</_>
        <_>
          0 3 3 9 2.</_>
        <_>
          3 12 3 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 6 3 -1.</_>
        <_>
          4 2 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 14 18 -1.</_>
        <_>
          1 0 7 9 2.</_>
        <_>
          8 9 7 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 20 24 -1.</_>
        <_>
          3 1 10 12 2.</_>
        <_>
          13 13 10 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 7 10 2 -1.</_>
        <_>
          18 7 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 16 9 4 -1.</_>
        <_>
          8 18 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 22 4 -1.</_>
        <_>
          1 3 11 2 2.</_>
        <_>
          12 5 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 12 14 -1.</_>
        <_>
          10 7 4 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 13 6 -1.</_>
        <_>
          0 21 13 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 6 23 -1.</_>
        <_>
          20 1 3 23 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 5 16 -1.</_>
        <_>
          8 16 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 9 8 11 -1.</_>
        <_>
          21 9 4 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 12 2 -1.</_>
        <_>
          8 0 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 14 15 -1.</_>
        <_>
          14 10 7 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 21 8 4 -1.</_>
        <_>
          17 23 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 6 10 -1.</_>
        <_>
          0 5 3 5 2.</_>
        <_>
          3 10 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 12 19 -1.</_>
        <_>
          11 6 6 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 18 6 -1.</_>
        <_>
          13 10 6 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 15 10 -1.</_>
        <_>
          4 16 15 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 4 18 -1.</_>
        <_>
          14 16 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 4 6 -1.</_>
        <_>
          11 9 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 19 22 5 -1.</_>
        <_>
          14 19 11 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 10 8 -1.</_>
        <_>
          5 15 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 18 21 -1.</_>
        <_>
          6 3 6 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 14 12 -1.</_>
        <_>
          0 0 7 6 2.</_>
        <_>
          7 6 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 16 4 -1.</_>
        <_>
          2 7 16 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 12 20 -1.</_>
        <_>
          10 1 4 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 9 4 -1.</_>
        <_>
          8 7 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 10 19 -1.</_>
        <_>
          9 2 5 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 12 3 -1.</_>
        <_>
          5 16 4 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 18 6 4 -1.</_>
        <_>
          3 20 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 21 20 2 -1.</_>
        <_>
          11 21 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 21 12 -1.</_>
        <_>
          11 12 7 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 21 21 -1.</_>
        <_>
          10 11 7 7 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 8 2 -1.</_>
        <_>
          19 0 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 11 12 -1.</_>
        <_>
          4 16 11 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 0 2 18 -1.</_>
        <_>
          22 6 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 18 10 6 -1.</_>
        <_>
          8 21 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 19 18 6 -1.</_>
        <_>
          2 22 18 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 2 3 -1.</_>
        <_>
          12 12 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 10 18 -1.</_>
        <_>
          15 5 5 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 8 3 3 -1.</_>
        <_>
          16 9 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 14 22 -1.</_>
        <_>
          1 2 7 11 2.</_>
        <_>
          8 13 7 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 14 5 2 -1.</_>
        <_>
          15 15 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 5 4 14 -1.</_>
        <_>
          21 5 2 7 2.</_>
        <_>
          23 12 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 14 10 -1.</_>
        <_>
          12 14 7 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 3 6 4 -1.</_>
        <_>
          16 5 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 12 11 -1.</_>
        <_>
          9 12 6 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 13 7 12 -1.</_>
        <_>
          15 19 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 12 10 -1.</_>
        <_>
          4 2 4 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 17 8 4 -1.</_>
        <_>
          10 19 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 15 15 -1.</_>
        <_>
          4 14 15 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 18 20 6 -1.</_>
        <_>
          5 21 20 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 5 6 -1.</_>
        <_>
          7 10 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 12 17 -1.</_>
        <_>
          9 0 4 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 2 10 -1.</_>
        <_>
          5 10 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 14 1 -1.</_>
        <_>
          14 4 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 9 9 -1.</_>
        <_>
          12 17 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 11 15 -1.</_>
        <_>
          14 9 11 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 20 4 -1.</_>
        <_>
          1 3 10 2 2.</_>
        <_>
          11 5 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 12 9 -1.</_>
        <_>
          13 9 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 2 8 -1.</_>
        <_>
          8 8 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 24 21 -1.</_>
        <_>
          9 1 8 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 12 22 -1.</_>
        <_>
          8 2 4 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 14 22 -1.</_>
        <_>
          11 1 7 11 2.</_>
        <_>
          18 12 7 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 12 16 -1.</_>
        <_>
          11 3 6 8 2.</_>
        <_>
          17 11 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 15 10 9 -1.</_>
        <_>
          19 15 5 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 15 9 -1.</_>
        <_>
          15 15 5 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 12 22 -1.</_>
        <_>
          19 1 6 22 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 4 14 -1.</_>
        <_>
          6 16 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 13 6 -1.</_>
        <_>
          6 18 13 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 20 10 3 -1.</_>
        <_>
          20 20 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 3 6 10 -1.</_>
        <_>
          19 3 3 5 2.</_>
        <_>
          22 8 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 15 12 -1.</_>
        <_>
          8 13 15 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 19 9 6 -1.</_>
        <_>
          1 22 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 23 22 2 -1.</_>
        <_>
          11 23 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 10 6 -1.</_>
        <_>
          12 8 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 10 2 12 -1.</_>
        <_>
          19 16 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 15 14 -1.</_>
        <_>
          11 0 5 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 17 6 6 -1.</_>
        <_>
          9 20 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 10 2 -1.</_>
        <_>
          18 0 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 10 14 -1.</_>
        <_>
          0 1 5 7 2.</_>
        <_>
          5 8 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 12 8 -1.</_>
        <_>
          0 4 6 4 2.</_>
        <_>
          6 8 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 9 19 -1.</_>
        <_>
          7 1 3 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 10 6 -1.</_>
        <_>
          0 5 5 3 2.</_>
        <_>
          5 8 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 6 5 -1.</_>
        <_>
          7 0 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 9 9 -1.</_>
        <_>
          19 4 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 16 12 9 -1.</_>
        <_>
          14 16 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 10 2 -1.</_>
        <_>
          11 14 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 10 9 -1.</_>
        <_>
          8 11 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 8 6 16 -1.</_>
        <_>
          19 8 3 8 2.</_>
        <_>
          22 16 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 9 15 -1.</_>
        <_>
          7 5 3 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 14 11 -1.</_>
        <_>
          12 10 7 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 16 11 9 -1.</_>
        <_>
          9 19 11 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 22 24 -1.</_>
        <_>
          3 9 22 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 10 8 -1.</_>
        <_>
          12 6 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 10 2 -1.</_>
        <_>
          5 13 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 7 15 -1.</_>
        <_>
          12 15 7 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 23 22 -1.</_>
        <_>
          2 11 23 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 21 14 4 -1.</_>
        <_>
          11 23 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 16 8 9 -1.</_>
        <_>
          11 16 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 18 6 -1.</_>
        <_>
          10 14 9 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 18 6 -1.</_>
        <_>
          6 13 6 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 18 9 4 -1.</_>
        <_>
          7 20 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 10 24 -1.</_>
        <_>
          15 0 5 12 2.</_>
        <_>
          20 12 5 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 14 4 -1.</_>
        <_>
          11 2 7 2 2.</_>
        <_>
          18 4 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 14 18 -1.</_>
        <_>
          10 13 14 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 18 6 7 -1.</_>
        <_>
          22 18 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 18 6 -1.</_>
        <_>
          9 6 6 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 8 4 -1.</_>
        <_>
          13 17 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 6 18 -1.</_>
        <_>
          3 0 2 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 12 9 -1.</_>
        <_>
          12 10 12 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 22 21 -1.</_>
        <_>
          1 11 22 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 4 17 -1.</_>
        <_>
          17 5 2 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 20 8 -1.</_>
        <_>
          2 1 10 4 2.</_>
        <_>
          12 5 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 21 12 -1.</_>
        <_>
          10 15 7 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 19 14 5 -1.</_>
        <_>
          8 19 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 9 18 -1.</_>
        <_>
          11 4 3 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 24 8 -1.</_>
        <_>
          9 4 8 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 3 2 10 -1.</_>
        <_>
          22 3 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 8 1 -1.</_>
        <_>
          10 4 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 10 6 -1.</_>
        <_>
          11 7 5 3 2.</_>
        <_>
          16 10 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 23 12 1 -1.</_>
        <_>
          19 23 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 24 18 -1.</_>
        <_>
          8 7 8 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 2 11 -1.</_>
        <_>
          2 3 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 16 6 -1.</_>
        <_>
          0 15 8 3 2.</_>
        <_>
          8 18 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 2 16 -1.</_>
        <_>
          9 16 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 15 10 -1.</_>
        <_>
          3 19 15 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 19 16 5 -1.</_>
        <_>
          16 19 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 21 14 4 -1.</_>
        <_>
          7 21 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 9 12 12 -1.</_>
        <_>
          17 13 4 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 6 4 -1.</_>
        <_>
          14 9 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 3 6 15 -1.</_>
        <_>
          19 8 6 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 8 6 -1.</_>
        <_>
          4 8 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 12 21 -1.</_>
        <_>
          11 2 6 21 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 9 11 -1.</_>
        <_>
          3 5 3 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 8 12 -1.</_>
        <_>
          4 15 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 11 6 -1.</_>
        <_>
          8 20 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 8 4 -1.</_>
        <_>
          14 9 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 14 23 -1.</_>
        <_>
          18 0 7 23 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 12 6 3 -1.</_>
        <_>
          21 12 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 12 20 -1.</_>
        <_>
          5 2 4 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 11 3 -1.</_>
        <_>
          7 14 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 19 21 -1.</_>
        <_>
          4 11 19 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 14 6 -1.</_>
        <_>
          11 7 7 3 2.</_>
        <_>
          18 10 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 12 23 -1.</_>
        <_>
          13 0 4 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 18 4 -1.</_>
        <_>
          3 5 18 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 6 12 -1.</_>
        <_>
          0 10 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 13 12 -1.</_>
        <_>
          6 15 13 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 21 10 4 -1.</_>
        <_>
          12 23 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 6 4 -1.</_>
        <_>
          13 6 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 9 23 -1.</_>
        <_>
          14 0 3 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 9 12 -1.</_>
        <_>
          11 14 9 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 10 1 -1.</_>
        <_>
          5 0 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 15 5 10 -1.</_>
        <_>
          18 20 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 16 6 -1.</_>
        <_>
          1 0 8 3 2.</_>
        <_>
          9 3 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 16 15 -1.</_>
        <_>
          13 8 8 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 8 18 -1.</_>
        <_>
          1 4 4 9 2.</_>
        <_>
          5 13 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 12 15 -1.</_>
        <_>
          11 4 6 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 18 16 -1.</_>
        <_>
          7 3 9 8 2.</_>
        <_>
          16 11 9 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 14 4 11 -1.</_>
        <_>
          23 14 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 23 24 2 -1.</_>
        <_>
          12 23 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 18 20 7 -1.</_>
        <_>
          12 18 10 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 5 3 -1.</_>
        <_>
          14 7 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 8 2 -1.</_>
        <_>
          1 9 4 1 2.</_>
        <_>
          5 10 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 18 12 -1.</_>
        <_>
          8 0 6 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 9 23 -1.</_>
        <_>
          3 2 3 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 6 3 -1.</_>
        <_>
          3 7 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 12 14 -1.</_>
        <_>
          13 5 6 7 2.</_>
        <_>
          19 12 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 18 21 6 -1.</_>
        <_>
          8 20 7 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 9 5 -1.</_>
        <_>
          11 12 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 6 6 -1.</_>
        <_>
          13 12 2 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 24 12 1 -1.</_>
        <_>
          6 24 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 15 9 -1.</_>
        <_>
          10 14 5 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 15 13 -1.</_>
        <_>
          12 12 5 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 9 3 -1.</_>
        <_>
          7 10 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 12 21 -1.</_>
        <_>
          15 9 4 7 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 8 12 -1.</_>
        <_>
          0 2 4 6 2.</_>
        <_>
          4 8 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 14 1 -1.</_>
        <_>
          17 0 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 1 6 18 -1.</_>
        <_>
          22 1 3 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 16 8 -1.</_>
        <_>
          6 0 8 4 2.</_>
        <_>
          14 4 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 15 12 -1.</_>
        <_>
          7 9 5 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 14 5 6 -1.</_>
        <_>
          11 17 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 15 2 10 -1.</_>
        <_>
          15 15 1 5 2.</_>
        <_>
          16 20 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 7 2 18 -1.</_>
        <_>
          18 16 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 6 14 -1.</_>
        <_>
          3 5 3 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 19 24 -1.</_>
        <_>
          1 8 19 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 12 12 -1.</_>
        <_>
          6 16 12 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 18 16 6 -1.</_>
        <_>
          4 21 16 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 20 20 3 -1.</_>
        <_>
          14 20 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 2 6 -1.</_>
        <_>
          14 9 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 9 9 -1.</_>
        <_>
          11 10 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 23 16 2 -1.</_>
        <_>
          10 23 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 6 6 16 -1.</_>
        <_>
          19 6 3 8 2.</_>
        <_>
          22 14 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 5 3 -1.</_>
        <_>
          14 13 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 14 4 7 -1.</_>
        <_>
          22 14 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 9 12 -1.</_>
        <_>
          11 19 9 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 12 16 -1.</_>
        <_>
          13 2 6 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 4 10 12 -1.</_>
        <_>
          15 4 5 6 2.</_>
        <_>
          20 10 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 12 14 -1.</_>
        <_>
          12 3 6 7 2.</_>
        <_>
          18 10 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 10 13 -1.</_>
        <_>
          15 11 5 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 15 4 -1.</_>
        <_>
          6 19 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 11 9 -1.</_>
        <_>
          5 16 11 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 18 9 -1.</_>
        <_>
          6 8 6 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 5 6 -1.</_>
        <_>
          8 9 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 9 19 -1.</_>
        <_>
          8 0 3 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 10 6 -1.</_>
        <_>
          8 5 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 21 12 -1.</_>
        <_>
          7 13 7 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 15 8 -1.</_>
        <_>
          1 19 15 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 8 20 -1.</_>
        <_>
          12 0 4 10 2.</_>
        <_>
          16 10 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 16 8 -1.</_>
        <_>
          0 2 8 4 2.</_>
        <_>
          8 6 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 18 6 -1.</_>
        <_>
          13 11 6 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 16 2 -1.</_>
        <_>
          9 0 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 20 1 -1.</_>
        <_>
          13 0 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 24 20 -1.</_>
        <_>
          1 10 24 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 11 9 9 -1.</_>
        <_>
          13 14 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 9 6 -1.</_>
        <_>
          7 7 3 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 12 14 -1.</_>
        <_>
          12 9 4 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 4 4 -1.</_>
        <_>
          13 17 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 21 6 3 -1.</_>
        <_>
          3 21 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 22 8 -1.</_>
        <_>
          3 1 11 4 2.</_>
        <_>
          14 5 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 20 3 -1.</_>
        <_>
          5 9 20 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 10 24 -1.</_>
        <_>
          15 1 5 12 2.</_>
        <_>
          20 13 5 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 4 8 -1.</_>
        <_>
          1 10 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 6 16 -1.</_>
        <_>
          20 0 2 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 8 13 -1.</_>
        <_>
          9 1 4 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 20 4 -1.</_>
        <_>
          2 3 10 2 2.</_>
        <_>
          12 5 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 9 16 -1.</_>
        <_>
          15 6 3 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 10 6 -1.</_>
        <_>
          5 17 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 11 4 14 -1.</_>
        <_>
          18 11 2 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 17 12 8 -1.</_>
        <_>
          8 17 4 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 21 5 4 -1.</_>
        <_>
          18 23 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 19 5 6 -1.</_>
        <_>
          6 22 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 25 2 -1.</_>
        <_>
          0 2 25 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 5 6 -1.</_>
        <_>
          11 2 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 6 19 -1.</_>
        <_>
          6 4 2 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 22 12 3 -1.</_>
        <_>
          8 22 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 15 6 -1.</_>
        <_>
          5 11 5 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 2 3 17 -1.</_>
        <_>
          20 2 1 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 20 9 4 -1.</_>
        <_>
          7 22 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 24 1 -1.</_>
        <_>
          12 1 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 18 18 -1.</_>
        <_>
          7 0 9 9 2.</_>
        <_>
          16 9 9 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 9 15 -1.</_>
        <_>
          0 15 9 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 9 18 -1.</_>
        <_>
          8 16 9 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 12 10 -1.</_>
        <_>
          8 17 12 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 17 14 8 -1.</_>
        <_>
          17 17 7 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 9 1 8 -1.</_>
        <_>
          21 13 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 22 22 3 -1.</_>
        <_>
          11 22 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 1 8 -1.</_>
        <_>
          4 17 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 7 4 12 -1.</_>
        <_>
          23 7 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 9 24 -1.</_>
        <_>
          7 0 3 24 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 10 10 -1.</_>
        <_>
          0 3 5 5 2.</_>
        <_>
          5 8 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 15 24 -1.</_>
        <_>
          6 0 5 24 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 16 8 -1.</_>
        <_>
          14 9 8 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 14 12 -1.</_>
        <_>
          4 15 14 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 18 8 6 -1.</_>
        <_>
          17 21 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 8 12 -1.</_>
        <_>
          3 11 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 3 6 -1.</_>
        <_>
          5 9 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 3 15 -1.</_>
        <_>
          2 6 1 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 12 20 -1.</_>
        <_>
          5 0 6 10 2.</_>
        <_>
          11 10 6 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 7 6 16 -1.</_>
        <_>
          19 7 2 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 17 2 -1.</_>
        <_>
          5 8 17 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 11 15 -1.</_>
        <_>
          10 15 11 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 17 17 6 -1.</_>
        <_>
          1 20 17 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 9 7 9 -1.</_>
        <_>
          15 12 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 25 16 -1.</_>
        <_>
          0 9 25 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 20 2 -1.</_>
        <_>
          11 0 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 17 22 8 -1.</_>
        <_>
          0 21 22 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 20 2 -1.</_>
        <_>
          0 13 10 1 2.</_>
        <_>
          10 14 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 6 20 -1.</_>
        <_>
          16 2 2 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 8 12 -1.</_>
        <_>
          10 9 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 5 2 -1.</_>
        <_>
          16 8 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 24 9 1 -1.</_>
        <_>
          10 24 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 13 10 -1.</_>
        <_>
          7 19 13 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 6 3 -1.</_>
        <_>
          8 12 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 1 4 2 -1.</_>
        <_>
          23 1 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 22 4 2 -1.</_>
        <_>
          22 22 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 22 8 -1.</_>
        <_>
          3 4 22 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 15 9 -1.</_>
        <_>
          10 11 5 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 9 15 -1.</_>
        <_>
          9 6 3 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 6 4 -1.</_>
        <_>
          4 5 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 6 12 -1.</_>
        <_>
          11 15 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 23 10 2 -1.</_>
        <_>
          0 24 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 24 23 -1.</_>
        <_>
          9 2 8 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 15 5 6 -1.</_>
        <_>
          12 17 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 15 13 -1.</_>
        <_>
          12 11 5 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 6 14 -1.</_>
        <_>
          0 4 3 7 2.</_>
        <_>
          3 11 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 3 15 -1.</_>
        <_>
          5 5 1 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 4 14 -1.</_>
        <_>
          1 3 2 7 2.</_>
        <_>
          3 10 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 21 4 -1.</_>
        <_>
          8 1 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 14 2 -1.</_>
        <_>
          18 0 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 12 9 -1.</_>
        <_>
          17 7 4 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 12 22 -1.</_>
        <_>
          0 1 6 11 2.</_>
        <_>
          6 12 6 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 7 9 9 -1.</_>
        <_>
          13 10 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 3 21 -1.</_>
        <_>
          16 9 3 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 12 2 -1.</_>
        <_>
          8 2 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 10 3 -1.</_>
        <_>
          15 6 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 17 18 8 -1.</_>
        <_>
          8 17 6 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 12 8 -1.</_>
        <_>
          7 1 6 4 2.</_>
        <_>
          13 5 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 6 4 -1.</_>
        <_>
          13 10 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 17 16 2 -1.</_>
        <_>
          5 17 8 1 2.</_>
        <_>
          13 18 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 10 14 -1.</_>
        <_>
          8 16 10 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 9 10 -1.</_>
        <_>
          3 19 9 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 19 12 6 -1.</_>
        <_>
          19 19 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 7 6 4 -1.</_>
        <_>
          17 9 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 19 24 -1.</_>
        <_>
          5 8 19 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 10 17 -1.</_>
        <_>
          10 6 5 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 11 2 -1.</_>
        <_>
          7 13 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 15 23 -1.</_>
        <_>
          10 1 5 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 24 18 -1.</_>
        <_>
          8 13 8 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 6 3 -1.</_>
        <_>
          8 14 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 14 12 -1.</_>
        <_>
          13 10 7 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 5 2 20 -1.</_>
        <_>
          22 15 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 9 12 -1.</_>
        <_>
          3 16 9 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 19 9 6 -1.</_>
        <_>
          15 22 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 7 2 9 -1.</_>
        <_>
          18 10 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 9 21 -1.</_>
        <_>
          4 2 3 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 6 8 -1.</_>
        <_>
          4 6 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 21 6 -1.</_>
        <_>
          11 7 7 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 5 9 4 -1.</_>
        <_>
          11 7 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 12 8 -1.</_>
        <_>
          12 17 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 20 18 5 -1.</_>
        <_>
          9 20 9 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 6 10 -1.</_>
        <_>
          7 20 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 17 7 4 -1.</_>
        <_>
          14 19 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 5 9 15 -1.</_>
        <_>
          14 5 3 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 15 11 -1.</_>
        <_>
          5 0 5 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 10 3 -1.</_>
        <_>
          7 12 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 12 23 -1.</_>
        <_>
          14 0 4 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 7 3 -1.</_>
        <_>
          10 9 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 8 1 -1.</_>
        <_>
          19 1 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 13 12 12 -1.</_>
        <_>
          12 17 12 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 6 17 -1.</_>
        <_>
          5 2 2 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 6 16 -1.</_>
        <_>
          17 7 2 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 19 7 4 -1.</_>
        <_>
          14 21 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 10 2 -1.</_>
        <_>
          8 13 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 11 2 -1.</_>
        <_>
          8 9 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 12 2 -1.</_>
        <_>
          6 0 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 24 6 -1.</_>
        <_>
          9 1 8 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 15 18 -1.</_>
        <_>
          9 12 15 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 9 6 4 -1.</_>
        <_>
          17 11 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 9 8 -1.</_>
        <_>
          12 10 3 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 23 12 -1.</_>
        <_>
          2 15 23 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 9 4 16 -1.</_>
        <_>
          23 9 2 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 10 4 15 -1.</_>
        <_>
          19 15 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 6 20 -1.</_>
        <_>
          0 14 6 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 22 12 -1.</_>
        <_>
          0 7 11 6 2.</_>
        <_>
          11 13 11 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 18 6 -1.</_>
        <_>
          2 2 9 3 2.</_>
        <_>
          11 5 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 18 6 -1.</_>
        <_>
          6 0 6 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 2 14 -1.</_>
        <_>
          3 0 1 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 18 16 -1.</_>
        <_>
          3 11 18 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 2 12 -1.</_>
        <_>
          11 17 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 7 2 12 -1.</_>
        <_>
          13 11 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 5 8 14 -1.</_>
        <_>
          11 5 4 7 2.</_>
        <_>
          15 12 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 14 6 -1.</_>
        <_>
          0 3 7 3 2.</_>
        <_>
          7 6 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 6 12 -1.</_>
        <_>
          17 0 2 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 9 12 -1.</_>
        <_>
          5 3 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 3 1 15 -1.</_>
        <_>
          24 8 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 14 2 -1.</_>
        <_>
          5 13 14 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 3 16 -1.</_>
        <_>
          9 16 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 19 11 6 -1.</_>
        <_>
          6 22 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 10 5 14 -1.</_>
        <_>
          17 17 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 8 8 -1.</_>
        <_>
          4 6 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 8 11 -1.</_>
        <_>
          16 12 4 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 8 2 -1.</_>
        <_>
          10 14 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 8 3 -1.</_>
        <_>
          9 13 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 20 16 3 -1.</_>
        <_>
          8 20 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 4 6 -1.</_>
        <_>
          14 9 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 18 9 -1.</_>
        <_>
          7 10 6 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 18 12 -1.</_>
        <_>
          10 17 6 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 22 6 2 -1.</_>
        <_>
          22 22 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 6 7 -1.</_>
        <_>
          13 12 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 17 2 -1.</_>
        <_>
          6 12 17 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 9 23 -1.</_>
        <_>
          3 0 3 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 10 10 -1.</_>
        <_>
          13 9 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 5 24 -1.</_>
        <_>
          5 9 5 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 2 10 10 -1.</_>
        <_>
          15 2 5 5 2.</_>
        <_>
          20 7 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 14 1 -1.</_>
        <_>
          10 0 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 4 6 3 -1.</_>
        <_>
          20 4 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 6 25 -1.</_>
        <_>
          17 0 2 25 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 7 4 -1.</_>
        <_>
          2 10 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 21 18 -1.</_>
        <_>
          10 12 7 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 18 18 -1.</_>
        <_>
          10 13 6 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 5 4 -1.</_>
        <_>
          8 7 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 18 12 -1.</_>
        <_>
          6 6 6 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 8 3 4 -1.</_>
        <_>
          16 10 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 9 6 -1.</_>
        <_>
          10 16 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 11 9 -1.</_>
        <_>
          8 13 11 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 20 9 5 -1.</_>
        <_>
          18 20 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 16 4 -1.</_>
        <_>
          1 8 8 2 2.</_>
        <_>
          9 10 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 6 10 -1.</_>
        <_>
          7 8 3 5 2.</_>
        <_>
          10 13 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 8 8 -1.</_>
        <_>
          1 5 4 4 2.</_>
        <_>
          5 9 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 15 4 8 -1.</_>
        <_>
          16 19 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 1 21 -1.</_>
        <_>
          0 9 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 21 15 3 -1.</_>
        <_>
          13 21 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 3 5 10 -1.</_>
        <_>
          19 8 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 9 10 -1.</_>
        <_>
          5 20 9 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 13 4 3 -1.</_>
        <_>
          15 14 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 12 18 -1.</_>
        <_>
          0 7 6 9 2.</_>
        <_>
          6 16 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 12 18 -1.</_>
        <_>
          13 3 6 9 2.</_>
        <_>
          19 12 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 4 3 -1.</_>
        <_>
          11 11 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 8 5 -1.</_>
        <_>
          21 0 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 9 21 -1.</_>
        <_>
          15 1 3 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 8 8 16 -1.</_>
        <_>
          16 8 4 8 2.</_>
        <_>
          20 16 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 4 10 -1.</_>
        <_>
          8 5 2 5 2.</_>
        <_>
          10 10 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 8 3 -1.</_>
        <_>
          10 4 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 5 8 12 -1.</_>
        <_>
          12 9 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 13 8 2 -1.</_>
        <_>
          13 14 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 9 24 -1.</_>
        <_>
          15 1 3 24 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 24 18 -1.</_>
        <_>
          0 10 24 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 15 15 -1.</_>
        <_>
          8 5 5 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 3 14 -1.</_>
        <_>
          5 1 1 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 21 18 2 -1.</_>
        <_>
          5 21 9 1 2.</_>
        <_>
          14 22 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 12 18 -1.</_>
        <_>
          9 6 4 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 15 9 -1.</_>
        <_>
          12 12 5 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 5 1 18 -1.</_>
        <_>
          18 11 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 4 10 -1.</_>
        <_>
          3 14 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 14 12 -1.</_>
        <_>
          3 16 14 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 25 6 -1.</_>
        <_>
          0 22 25 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 13 24 -1.</_>
        <_>
          7 8 13 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 3 4 -1.</_>
        <_>
          4 8 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 20 16 5 -1.</_>
        <_>
          16 20 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 6 5 -1.</_>
        <_>
          3 10 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 9 1 16 -1.</_>
        <_>
          18 17 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 9 12 15 -1.</_>
        <_>
          13 14 12 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 15 10 6 -1.</_>
        <_>
          8 18 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 12 25 -1.</_>
        <_>
          11 0 4 25 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 4 3 -1.</_>
        <_>
          7 12 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 8 3 -1.</_>
        <_>
          5 11 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 22 8 3 -1.</_>
        <_>
          21 22 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 3 4 -1.</_>
        <_>
          8 10 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 17 15 -1.</_>
        <_>
          6 12 17 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 8 11 -1.</_>
        <_>
          8 10 4 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 12 20 -1.</_>
        <_>
          13 13 12 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 10 3 -1.</_>
        <_>
          12 15 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 9 18 -1.</_>
        <_>
          14 0 3 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 18 23 -1.</_>
        <_>
          13 0 6 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 18 7 4 -1.</_>
        <_>
          7 20 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 8 1 -1.</_>
        <_>
          4 13 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 9 12 -1.</_>
        <_>
          8 3 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 8 2 -1.</_>
        <_>
          7 16 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 12 3 -1.</_>
        <_>
          2 10 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 24 15 -1.</_>
        <_>
          8 6 8 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 10 5 -1.</_>
        <_>
          12 8 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 6 6 14 -1.</_>
        <_>
          19 6 3 7 2.</_>
        <_>
          22 13 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 14 2 -1.</_>
        <_>
          11 0 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 14 10 -1.</_>
        <_>
          0 0 7 5 2.</_>
        <_>
          7 5 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 9 21 -1.</_>
        <_>
          6 3 3 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 14 12 -1.</_>
        <_>
          0 6 7 6 2.</_>
        <_>
          7 12 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 14 2 -1.</_>
        <_>
          17 0 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 8 4 -1.</_>
        <_>
          1 5 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 19 15 -1.</_>
        <_>
          2 15 19 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 20 22 -1.</_>
        <_>
          4 12 20 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 6 22 -1.</_>
        <_>
          6 3 2 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 5 5 3 -1.</_>
        <_>
          12 6 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 11 4 -1.</_>
        <_>
          1 8 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 10 1 -1.</_>
        <_>
          7 1 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 16 7 3 -1.</_>
        <_>
          15 17 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 18 8 -1.</_>
        <_>
          0 0 9 4 2.</_>
        <_>
          9 4 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 24 14 1 -1.</_>
        <_>
          16 24 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 16 4 -1.</_>
        <_>
          8 1 8 2 2.</_>
        <_>
          16 3 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 24 4 1 -1.</_>
        <_>
          23 24 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 10 5 -1.</_>
        <_>
          14 9 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 8 6 -1.</_>
        <_>
          9 15 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 13 2 10 -1.</_>
        <_>
          23 18 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 24 21 -1.</_>
        <_>
          9 11 8 7 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 24 15 -1.</_>
        <_>
          9 14 8 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 9 8 -1.</_>
        <_>
          8 21 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 12 13 -1.</_>
        <_>
          4 2 4 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 14 10 -1.</_>
        <_>
          11 6 7 5 2.</_>
        <_>
          18 11 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 1 14 -1.</_>
        <_>
          1 17 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 15 7 9 -1.</_>
        <_>
          12 18 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 12 2 -1.</_>
        <_>
          6 9 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 4 2 -1.</_>
        <_>
          7 9 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 22 15 1 -1.</_>
        <_>
          5 22 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 7 14 -1.</_>
        <_>
          12 15 7 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 8 12 -1.</_>
        <_>
          9 17 8 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 12 2 -1.</_>
        <_>
          8 9 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 21 24 -1.</_>
        <_>
          1 8 21 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 24 18 -1.</_>
        <_>
          8 6 8 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 7 3 -1.</_>
        <_>
          10 11 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 14 17 -1.</_>
        <_>
          13 8 7 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 14 12 -1.</_>
        <_>
          11 9 7 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 4 16 -1.</_>
        <_>
          6 17 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 8 6 2 -1.</_>
        <_>
          17 8 3 1 2.</_>
        <_>
          20 9 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 21 9 4 -1.</_>
        <_>
          0 23 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 12 8 -1.</_>
        <_>
          13 4 6 4 2.</_>
        <_>
          19 8 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 12 1 -1.</_>
        <_>
          8 0 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 4 2 -1.</_>
        <_>
          6 16 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 9 3 -1.</_>
        <_>
          12 12 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 23 12 1 -1.</_>
        <_>
          17 23 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 9 6 3 -1.</_>
        <_>
          15 10 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 18 4 -1.</_>
        <_>
          7 4 9 2 2.</_>
        <_>
          16 6 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 12 16 -1.</_>
        <_>
          11 9 4 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 14 4 -1.</_>
        <_>
          0 14 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 21 18 -1.</_>
        <_>
          11 11 7 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 2 18 -1.</_>
        <_>
          1 16 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 21 22 3 -1.</_>
        <_>
          12 21 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 17 6 6 -1.</_>
        <_>
          15 20 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 15 7 10 -1.</_>
        <_>
          15 20 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 12 15 -1.</_>
        <_>
          15 9 6 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 8 16 -1.</_>
        <_>
          18 8 4 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 11 3 -1.</_>
        <_>
          7 13 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 13 4 3 -1.</_>
        <_>
          12 14 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 1 -1.</_>
        <_>
          10 0 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 8 1 -1.</_>
        <_>
          4 10 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 18 9 -1.</_>
        <_>
          9 9 6 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 8 15 -1.</_>
        <_>
          12 15 8 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 15 6 -1.</_>
        <_>
          8 20 15 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 15 8 -1.</_>
        <_>
          7 14 5 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 10 4 -1.</_>
        <_>
          11 6 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 22 6 -1.</_>
        <_>
          1 3 11 3 2.</_>
        <_>
          12 6 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 1 16 -1.</_>
        <_>
          11 16 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 6 10 -1.</_>
        <_>
          9 5 3 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 15 8 9 -1.</_>
        <_>
          2 18 8 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 17 15 8 -1.</_>
        <_>
          6 17 5 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 24 8 1 -1.</_>
        <_>
          7 24 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 19 10 6 -1.</_>
        <_>
          7 22 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 18 15 -1.</_>
        <_>
          8 14 6 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 12 12 -1.</_>
        <_>
          0 5 6 6 2.</_>
        <_>
          6 11 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 0 3 22 -1.</_>
        <_>
          22 0 1 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 7 3 9 -1.</_>
        <_>
          21 10 1 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 4 9 -1.</_>
        <_>
          0 6 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 18 8 -1.</_>
        <_>
          6 0 9 4 2.</_>
        <_>
          15 4 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 8 4 -1.</_>
        <_>
          19 1 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 10 16 -1.</_>
        <_>
          15 3 5 8 2.</_>
        <_>
          20 11 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 20 10 3 -1.</_>
        <_>
          7 20 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 7 12 -1.</_>
        <_>
          5 7 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 13 2 -1.</_>
        <_>
          7 9 13 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 18 14 -1.</_>
        <_>
          11 0 6 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 14 4 4 -1.</_>
        <_>
          23 14 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 3 9 -1.</_>
        <_>
          0 10 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 14 9 3 -1.</_>
        <_>
          13 15 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 22 6 -1.</_>
        <_>
          0 0 11 3 2.</_>
        <_>
          11 3 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 9 5 14 -1.</_>
        <_>
          16 16 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 5 10 -1.</_>
        <_>
          14 17 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 8 2 -1.</_>
        <_>
          20 0 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 5 6 8 -1.</_>
        <_>
          14 9 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 1 10 -1.</_>
        <_>
          4 16 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 16 2 -1.</_>
        <_>
          8 19 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 14 14 -1.</_>
        <_>
          7 3 7 7 2.</_>
        <_>
          14 10 7 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 12 2 -1.</_>
        <_>
          7 15 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 14 19 -1.</_>
        <_>
          11 6 7 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 8 3 -1.</_>
        <_>
          10 7 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 9 4 -1.</_>
        <_>
          0 20 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 11 15 -1.</_>
        <_>
          4 14 11 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 10 15 -1.</_>
        <_>
          7 15 10 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 22 14 1 -1.</_>
        <_>
          18 22 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 2 10 -1.</_>
        <_>
          4 6 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 17 21 7 -1.</_>
        <_>
          7 17 7 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 6 12 -1.</_>
        <_>
          19 1 2 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 21 3 -1.</_>
        <_>
          9 9 7 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 22 12 2 -1.</_>
        <_>
          6 22 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 1 6 16 -1.</_>
        <_>
          19 1 3 8 2.</_>
        <_>
          22 9 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 8 3 -1.</_>
        <_>
          10 12 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 17 8 8 -1.</_>
        <_>
          2 21 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 16 3 8 -1.</_>
        <_>
          10 20 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 15 18 -1.</_>
        <_>
          10 12 15 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 1 15 -1.</_>
        <_>
          2 6 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 21 18 -1.</_>
        <_>
          7 8 7 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 8 8 6 -1.</_>
        <_>
          17 8 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 4 3 -1.</_>
        <_>
          15 11 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 9 15 -1.</_>
        <_>
          7 1 3 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 6 7 -1.</_>
        <_>
          3 7 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 15 20 -1.</_>
        <_>
          6 0 5 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 2 4 -1.</_>
        <_>
          5 5 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 14 2 3 -1.</_>
        <_>
          13 15 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 24 6 1 -1.</_>
        <_>
          3 24 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 12 6 -1.</_>
        <_>
          9 10 6 3 2.</_>
        <_>
          15 13 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 21 6 4 -1.</_>
        <_>
          2 23 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 15 21 9 -1.</_>
        <_>
          9 18 7 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 12 16 -1.</_>
        <_>
          1 16 12 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 18 21 -1.</_>
        <_>
          9 10 6 7 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 18 9 -1.</_>
        <_>
          9 14 6 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 15 6 6 -1.</_>
        <_>
          5 15 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 19 12 -1.</_>
        <_>
          0 9 19 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 12 3 12 -1.</_>
        <_>
          19 16 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 2 6 -1.</_>
        <_>
          6 5 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 6 22 -1.</_>
        <_>
          5 2 2 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 16 6 8 -1.</_>
        <_>
          22 16 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 12 11 -1.</_>
        <_>
          15 12 4 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 21 8 -1.</_>
        <_>
          11 0 7 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 10 20 -1.</_>
        <_>
          15 3 5 10 2.</_>
        <_>
          20 13 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 0 2 20 -1.</_>
        <_>
          23 0 1 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 17 22 -1.</_>
        <_>
          5 12 17 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 19 7 6 -1.</_>
        <_>
          2 21 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 12 9 -1.</_>
        <_>
          14 12 4 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 18 3 -1.</_>
        <_>
          13 13 6 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 8 2 -1.</_>
        <_>
          11 14 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 2 13 -1.</_>
        <_>
          2 5 1 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 18 12 -1.</_>
        <_>
          7 11 6 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 5 2 -1.</_>
        <_>
          12 15 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 23 20 -1.</_>
        <_>
          2 12 23 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 23 12 2 -1.</_>
        <_>
          11 23 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 13 16 -1.</_>
        <_>
          7 16 13 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 9 12 -1.</_>
        <_>
          9 16 9 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 8 2 6 -1.</_>
        <_>
          20 11 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 4 12 -1.</_>
        <_>
          4 17 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 20 14 4 -1.</_>
        <_>
          18 20 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 7 2 -1.</_>
        <_>
          5 9 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 12 3 -1.</_>
        <_>
          1 11 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 21 6 4 -1.</_>
        <_>
          1 23 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 7 12 -1.</_>
        <_>
          3 17 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 9 7 9 -1.</_>
        <_>
          18 12 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 14 11 -1.</_>
        <_>
          10 12 7 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 18 3 -1.</_>
        <_>
          7 9 6 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 16 10 8 -1.</_>
        <_>
          5 20 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 18 9 -1.</_>
        <_>
          10 14 6 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 10 6 -1.</_>
        <_>
          7 6 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 10 3 -1.</_>
        <_>
          9 6 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 24 22 -1.</_>
        <_>
          0 12 24 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 7 3 15 -1.</_>
        <_>
          19 12 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 9 2 -1.</_>
        <_>
          1 7 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 14 8 -1.</_>
        <_>
          7 0 7 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 22 12 3 -1.</_>
        <_>
          4 22 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 14 10 6 -1.</_>
        <_>
          14 16 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 6 16 -1.</_>
        <_>
          10 8 3 8 2.</_>
        <_>
          13 16 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 3 3 -1.</_>
        <_>
          10 11 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 8 3 -1.</_>
        <_>
          10 13 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 6 2 -1.</_>
        <_>
          5 0 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 2 6 -1.</_>
        <_>
          14 8 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 10 6 -1.</_>
        <_>
          13 17 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 14 2 -1.</_>
        <_>
          5 7 7 1 2.</_>
        <_>
          12 8 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 12 8 -1.</_>
        <_>
          12 8 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 18 8 -1.</_>
        <_>
          5 0 9 4 2.</_>
        <_>
          14 4 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 8 2 -1.</_>
        <_>
          4 14 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 5 10 -1.</_>
        <_>
          12 19 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 12 6 -1.</_>
        <_>
          8 20 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 2 12 -1.</_>
        <_>
          14 17 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 20 1 -1.</_>
        <_>
          12 0 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 12 1 12 -1.</_>
        <_>
          24 18 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 2 10 20 -1.</_>
        <_>
          15 2 5 10 2.</_>
        <_>
          20 12 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 12 23 -1.</_>
        <_>
          16 0 4 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 9 18 -1.</_>
        <_>
          7 6 3 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 17 9 6 -1.</_>
        <_>
          4 19 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 9 4 -1.</_>
        <_>
          1 2 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 10 11 -1.</_>
        <_>
          15 2 5 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 18 20 -1.</_>
        <_>
          5 1 9 10 2.</_>
        <_>
          14 11 9 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 20 14 -1.</_>
        <_>
          5 2 10 7 2.</_>
        <_>
          15 9 10 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 6 3 -1.</_>
        <_>
          5 8 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 21 9 3 -1.</_>
        <_>
          19 21 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 12 15 -1.</_>
        <_>
          6 15 4 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 19 1 6 -1.</_>
        <_>
          12 22 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 2 12 -1.</_>
        <_>
          9 15 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 18 6 -1.</_>
        <_>
          6 9 9 3 2.</_>
        <_>
          15 12 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 22 15 1 -1.</_>
        <_>
          9 22 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 21 24 1 -1.</_>
        <_>
          8 21 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 14 18 -1.</_>
        <_>
          9 0 7 9 2.</_>
        <_>
          16 9 7 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 7 12 -1.</_>
        <_>
          0 7 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 9 6 -1.</_>
        <_>
          4 4 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 4 15 -1.</_>
        <_>
          2 15 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 5 12 -1.</_>
        <_>
          4 15 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 18 14 4 -1.</_>
        <_>
          9 20 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 7 12 -1.</_>
        <_>
          6 16 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 7 16 -1.</_>
        <_>
          9 17 7 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 0 1 15 -1.</_>
        <_>
          23 5 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 16 9 -1.</_>
        <_>
          8 17 16 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 20 17 4 -1.</_>
        <_>
          4 22 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 14 14 -1.</_>
        <_>
          11 10 7 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 7 3 -1.</_>
        <_>
          8 9 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 23 18 2 -1.</_>
        <_>
          12 23 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 9 9 -1.</_>
        <_>
          19 13 3 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 16 5 6 -1.</_>
        <_>
          2 19 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 8 6 -1.</_>
        <_>
          15 9 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 15 2 10 -1.</_>
        <_>
          3 20 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 6 5 8 -1.</_>
        <_>
          18 10 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 11 4 -1.</_>
        <_>
          0 10 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 10 14 -1.</_>
        <_>
          13 5 5 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 16 4 -1.</_>
        <_>
          8 7 8 2 2.</_>
        <_>
          16 9 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 21 18 -1.</_>
        <_>
          8 7 7 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 12 7 -1.</_>
        <_>
          12 9 4 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 11 6 -1.</_>
        <_>
          3 8 11 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 21 12 -1.</_>
        <_>
          10 13 7 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 20 4 -1.</_>
        <_>
          0 18 20 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 7 2 -1.</_>
        <_>
          6 16 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 15 6 10 -1.</_>
        <_>
          19 15 3 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 8 2 16 -1.</_>
        <_>
          23 16 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 21 12 -1.</_>
        <_>
          11 15 7 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 18 17 4 -1.</_>
        <_>
          7 20 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 6 2 -1.</_>
        <_>
          14 13 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 8 23 -1.</_>
        <_>
          20 0 4 23 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 2 12 -1.</_>
        <_>
          4 4 1 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 8 18 -1.</_>
        <_>
          5 1 4 9 2.</_>
        <_>
          9 10 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 4 10 -1.</_>
        <_>
          9 19 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 4 16 -1.</_>
        <_>
          0 1 2 8 2.</_>
        <_>
          2 9 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 6 13 -1.</_>
        <_>
          9 2 2 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 21 10 3 -1.</_>
        <_>
          5 21 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 2 2 -1.</_>
        <_>
          14 12 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 6 18 -1.</_>
        <_>
          18 7 2 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 20 20 -1.</_>
        <_>
          10 1 10 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 20 14 -1.</_>
        <_>
          2 5 10 7 2.</_>
        <_>
          12 12 10 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 14 6 -1.</_>
        <_>
          6 3 7 3 2.</_>
        <_>
          13 6 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 8 6 -1.</_>
        <_>
          14 7 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 14 1 -1.</_>
        <_>
          10 2 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 10 3 5 -1.</_>
        <_>
          19 10 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 9 20 -1.</_>
        <_>
          3 3 3 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 14 3 -1.</_>
        <_>
          4 4 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 14 2 -1.</_>
        <_>
          14 4 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 9 13 -1.</_>
        <_>
          12 12 3 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 14 4 9 -1.</_>
        <_>
          11 17 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 10 15 -1.</_>
        <_>
          11 14 10 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 17 6 6 -1.</_>
        <_>
          10 20 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 10 14 -1.</_>
        <_>
          9 11 5 7 2.</_>
        <_>
          14 18 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 20 8 -1.</_>
        <_>
          0 4 10 4 2.</_>
        <_>
          10 8 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 9 8 -1.</_>
        <_>
          7 14 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 4 10 -1.</_>
        <_>
          7 16 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 3 14 -1.</_>
        <_>
          3 18 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 5 9 6 -1.</_>
        <_>
          11 8 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 20 10 5 -1.</_>
        <_>
          5 20 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 9 2 -1.</_>
        <_>
          0 12 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 22 12 3 -1.</_>
        <_>
          19 22 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 6 2 -1.</_>
        <_>
          1 12 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 22 22 1 -1.</_>
        <_>
          11 22 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 9 6 6 -1.</_>
        <_>
          20 11 2 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 15 17 10 -1.</_>
        <_>
          2 20 17 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 22 12 -1.</_>
        <_>
          1 14 22 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 1 14 -1.</_>
        <_>
          0 17 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 15 21 -1.</_>
        <_>
          15 11 5 7 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 15 23 -1.</_>
        <_>
          14 1 5 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 15 7 -1.</_>
        <_>
          11 9 5 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 13 8 3 -1.</_>
        <_>
          16 14 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 0 2 24 -1.</_>
        <_>
          23 8 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 14 5 6 -1.</_>
        <_>
          14 17 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 22 8 1 -1.</_>
        <_>
          15 22 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 9 17 -1.</_>
        <_>
          9 1 3 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 5 2 -1.</_>
        <_>
          14 9 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 14 1 -1.</_>
        <_>
          16 1 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 12 4 -1.</_>
        <_>
          0 2 6 2 2.</_>
        <_>
          6 4 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 20 1 -1.</_>
        <_>
          15 1 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 24 7 -1.</_>
        <_>
          8 3 8 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 8 4 4 -1.</_>
        <_>
          22 8 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 0 4 14 -1.</_>
        <_>
          23 0 2 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 6 3 -1.</_>
        <_>
          14 13 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 9 2 -1.</_>
        <_>
          9 14 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 24 10 1 -1.</_>
        <_>
          12 24 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 10 3 -1.</_>
        <_>
          6 0 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 12 3 -1.</_>
        <_>
          13 10 4 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 5 2 -1.</_>
        <_>
          13 11 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 4 23 -1.</_>
        <_>
          17 1 2 23 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 15 8 -1.</_>
        <_>
          5 12 15 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 6 4 -1.</_>
        <_>
          16 6 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 9 4 -1.</_>
        <_>
          14 10 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 10 10 -1.</_>
        <_>
          6 19 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 19 9 4 -1.</_>
        <_>
          8 21 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 13 24 12 -1.</_>
        <_>
          9 17 8 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 17 15 4 -1.</_>
        <_>
          7 19 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 10 2 -1.</_>
        <_>
          11 12 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 14 12 -1.</_>
        <_>
          9 13 7 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 9 3 16 -1.</_>
        <_>
          17 17 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 6 1 -1.</_>
        <_>
          13 0 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 19 4 -1.</_>
        <_>
          4 16 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 21 18 -1.</_>
        <_>
          7 12 7 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 8 20 -1.</_>
        <_>
          17 1 4 10 2.</_>
        <_>
          21 11 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 4 2 21 -1.</_>
        <_>
          24 4 1 21 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 6 24 -1.</_>
        <_>
          3 1 2 24 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 6 13 -1.</_>
        <_>
          7 0 2 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 5 2 -1.</_>
        <_>
          11 14 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 12 22 -1.</_>
        <_>
          0 3 6 11 2.</_>
        <_>
          6 14 6 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 10 3 14 -1.</_>
        <_>
          19 10 1 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 8 4 -1.</_>
        <_>
          11 12 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 15 7 -1.</_>
        <_>
          5 3 5 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 10 12 -1.</_>
        <_>
          7 6 5 6 2.</_>
        <_>
          12 12 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 3 8 22 -1.</_>
        <_>
          17 3 4 11 2.</_>
        <_>
          21 14 4 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 8 6 -1.</_>
        <_>
          0 7 8 2 3.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
