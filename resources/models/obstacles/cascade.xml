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
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-2.2569122314453125e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 2.3436013609170914e-02</internalNodes>
          <leafValues>
            -2.3257943987846375e-01 5.7972508668899536e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 -9.2747155576944351e-03</internalNodes>
          <leafValues>
            5.0262981653213501e-01 -2.1458172798156738e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -4.4361688196659088e-04</internalNodes>
          <leafValues>
            -5.6025350093841553e-01 2.1608519554138184e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 3.6154198460280895e-04</internalNodes>
          <leafValues>
            1.9737832248210907e-01 -4.7610169649124146e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -3.9995573461055756e-03</internalNodes>
          <leafValues>
            3.1064480543136597e-01 -1.8440422415733337e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 4.1810072958469391e-02</internalNodes>
          <leafValues>
            -1.2595604360103607e-01 4.7655898332595825e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -3.8240501453401521e-05</internalNodes>
          <leafValues>
            -3.4695234894752502e-01 1.3461107015609741e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -2.3009241558611393e-03</internalNodes>
          <leafValues>
            3.3203500509262085e-01 -1.3788986206054688e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -7.5041293166577816e-03</internalNodes>
          <leafValues>
            3.3264982700347900e-01 -1.3282725214958191e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -5.8977433945983648e-04</internalNodes>
          <leafValues>
            2.0403619110584259e-01 -2.8932023048400879e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -3.6262225359678268e-02</internalNodes>
          <leafValues>
            -6.0490733385086060e-01 7.1784339845180511e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 2.7990459930151701e-03</internalNodes>
          <leafValues>
            1.2336450815200806e-01 -3.5840043425559998e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 -4.5931693166494370e-03</internalNodes>
          <leafValues>
            2.6832935214042664e-01 -1.6238664090633392e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 3.0636154115200043e-03</internalNodes>
          <leafValues>
            -1.3718636333942413e-01 2.9897752404212952e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 -4.1792439296841621e-03</internalNodes>
          <leafValues>
            2.8554698824882507e-01 -1.5711840987205505e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 7.5545959407463670e-04</internalNodes>
          <leafValues>
            9.5535069704055786e-02 -4.1806915402412415e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 4.7381944023072720e-03</internalNodes>
          <leafValues>
            -9.6565440297126770e-02 4.6300557255744934e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -5.6986048817634583e-02</internalNodes>
          <leafValues>
            -7.3618054389953613e-01 5.1512081176042557e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -9.4524363521486521e-04</internalNodes>
          <leafValues>
            2.7941909432411194e-01 -1.2314403057098389e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 4.4772870838642120e-02</internalNodes>
          <leafValues>
            4.2454332113265991e-02 -7.8514236211776733e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -2.0338667673058808e-04</internalNodes>
          <leafValues>
            1.7025747895240784e-01 -1.7089721560478210e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -1.0922451037913561e-03</internalNodes>
          <leafValues>
            -3.3118093013763428e-01 1.1537418514490128e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 -1.2108655646443367e-03</internalNodes>
          <leafValues>
            2.3887491226196289e-01 -1.2130299955606461e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -6.6048372536897659e-04</internalNodes>
          <leafValues>
            1.6788612306118011e-01 -1.7134356498718262e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 -1.5274425968527794e-02</internalNodes>
          <leafValues>
            2.5452724099159241e-01 -1.2236492335796356e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 -4.2254142463207245e-02</internalNodes>
          <leafValues>
            -6.6523081064224243e-01 5.8458421379327774e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 -5.8181518688797951e-03</internalNodes>
          <leafValues>
            2.5923553109169006e-01 -1.4074625074863434e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -4.5554498210549355e-03</internalNodes>
          <leafValues>
            2.5492084026336670e-01 -1.2432393431663513e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 5.8627124875783920e-02</internalNodes>
          <leafValues>
            5.2208788692951202e-02 -5.6706511974334717e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 8.0332942306995392e-03</internalNodes>
          <leafValues>
            -1.2195033580064774e-01 2.4558930099010468e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 6.2091713771224022e-03</internalNodes>
          <leafValues>
            -1.0103914886713028e-01 2.7288028597831726e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 2.6012654416263103e-03</internalNodes>
          <leafValues>
            -7.2157345712184906e-02 3.8937103748321533e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 9.0638715773820877e-03</internalNodes>
          <leafValues>
            4.8758622258901596e-02 -6.7182165384292603e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 -5.4079340770840645e-04</internalNodes>
          <leafValues>
            1.2450504302978516e-01 -2.2431492805480957e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -7.1797566488385201e-03</internalNodes>
          <leafValues>
            -2.8223296999931335e-01 1.2263649702072144e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 -2.2924544289708138e-02</internalNodes>
          <leafValues>
            3.0484861135482788e-01 -9.3866772949695587e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 4.3240267038345337e-01</internalNodes>
          <leafValues>
            -4.1463539004325867e-02 6.2075263261795044e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -9.6497032791376114e-03</internalNodes>
          <leafValues>
            1.5713998675346375e-01 -1.7391361296176910e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -6.7661092616617680e-03</internalNodes>
          <leafValues>
            4.3808487057685852e-01 -6.2178105115890503e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -7.2753941640257835e-03</internalNodes>
          <leafValues>
            1.6311179101467133e-01 -1.8976016342639923e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 4.3909420492127538e-04</internalNodes>
          <leafValues>
            -1.9767825305461884e-01 1.5164898335933685e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -1.5575046418234706e-03</internalNodes>
          <leafValues>
            2.2721630334854126e-01 -1.1291328817605972e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 -2.2357595153152943e-03</internalNodes>
          <leafValues>
            2.3502735793590546e-01 -1.0939507931470871e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 2.3750101681798697e-03</internalNodes>
          <leafValues>
            9.2842675745487213e-02 -2.8197234869003296e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -6.2929000705480576e-03</internalNodes>
          <leafValues>
            3.5912862420082092e-01 -7.1816839277744293e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 6.3515760004520416e-02</internalNodes>
          <leafValues>
            3.9137396961450577e-02 -6.2150257825851440e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 -1.2452049180865288e-02</internalNodes>
          <leafValues>
            2.1803812682628632e-01 -1.0423906892538071e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -4.0406569838523865e-02</internalNodes>
          <leafValues>
            -9.0575379133224487e-01 2.4901198223233223e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 3.1301565468311310e-02</internalNodes>
          <leafValues>
            2.6312017813324928e-02 -5.4973787069320679e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 -3.7477505393326283e-03</internalNodes>
          <leafValues>
            1.8054164946079254e-01 -1.1788405478000641e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -5.6947013363242149e-03</internalNodes>
          <leafValues>
            2.2502911090850830e-01 -9.0869478881359100e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 -1.4570944476872683e-03</internalNodes>
          <leafValues>
            -2.8295540809631348e-01 6.9745957851409912e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -1.7948774620890617e-03</internalNodes>
          <leafValues>
            2.9814901947975159e-01 -6.7674085497856140e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 1.1110304296016693e-01</internalNodes>
          <leafValues>
            3.7041042000055313e-02 -5.5335646867752075e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 5.0580576062202454e-03</internalNodes>
          <leafValues>
            -5.9308178722858429e-02 3.4379342198371887e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -2.9362745117396116e-03</internalNodes>
          <leafValues>
            -3.4685048460960388e-01 5.9622287750244141e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 5.0769742578268051e-02</internalNodes>
          <leafValues>
            -4.3420836329460144e-02 5.4768562316894531e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 5.3885322995483875e-04</internalNodes>
          <leafValues>
            9.8317876458168030e-02 -2.0472478866577148e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 5.1146754994988441e-03</internalNodes>
          <leafValues>
            -4.0449518710374832e-02 4.6808892488479614e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 3.9658077061176300e-02</internalNodes>
          <leafValues>
            4.2593069374561310e-02 -4.3871226906776428e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-2.2248742580413818e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 60 1.4522997662425041e-02</internalNodes>
          <leafValues>
            -2.2497387230396271e-01 5.5431210994720459e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 -1.7983531579375267e-03</internalNodes>
          <leafValues>
            2.5083550810813904e-01 -3.6293330788612366e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 -1.1872880160808563e-02</internalNodes>
          <leafValues>
            4.0412861108779907e-01 -1.5100599825382233e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 -1.9935873569920659e-04</internalNodes>
          <leafValues>
            1.4794255793094635e-01 -3.9224523305892944e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -4.5412383042275906e-03</internalNodes>
          <leafValues>
            -4.6109452843666077e-01 1.5442985296249390e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -5.1664849743247032e-03</internalNodes>
          <leafValues>
            3.2844173908233643e-01 -1.6118015348911285e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 8.2054939121007919e-03</internalNodes>
          <leafValues>
            -1.1754124611616135e-01 3.9290127158164978e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 3.0311876907944679e-02</internalNodes>
          <leafValues>
            9.6640683710575104e-02 -5.1215296983718872e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 -8.4163330029696226e-05</internalNodes>
          <leafValues>
            -3.9174789190292358e-01 1.1917953193187714e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -1.7729657702147961e-03</internalNodes>
          <leafValues>
            3.3606013655662537e-01 -1.2186316400766373e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 3.5120770335197449e-03</internalNodes>
          <leafValues>
            -1.8021824955940247e-01 2.9173967242240906e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 2.0257483422756195e-01</internalNodes>
          <leafValues>
            4.8111520707607269e-02 -7.3913770914077759e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -2.0618345588445663e-03</internalNodes>
          <leafValues>
            2.1920442581176758e-01 -1.5347650647163391e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -8.3110211417078972e-03</internalNodes>
          <leafValues>
            2.9478287696838379e-01 -1.4582757651805878e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 2.5909575633704662e-03</internalNodes>
          <leafValues>
            -7.6871864497661591e-02 4.7759008407592773e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -4.4815323781222105e-04</internalNodes>
          <leafValues>
            1.6880822181701660e-01 -2.3049350082874298e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 -4.7205330338329077e-04</internalNodes>
          <leafValues>
            2.3903445899486542e-01 -1.3009282946586609e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 -2.3935537785291672e-02</internalNodes>
          <leafValues>
            -5.5469173192977905e-01 5.9893295168876648e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 3.3064594026654959e-03</internalNodes>
          <leafValues>
            -1.0834993422031403e-01 2.7084520459175110e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 4.5580539852380753e-02</internalNodes>
          <leafValues>
            5.2040930837392807e-02 -5.9211105108261108e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 -2.6409132406115532e-03</internalNodes>
          <leafValues>
            2.7312859892845154e-01 -1.1315768957138062e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 -7.1656936779618263e-03</internalNodes>
          <leafValues>
            2.7512899041175842e-01 -8.8662445545196533e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -1.5366943262051791e-04</internalNodes>
          <leafValues>
            1.4304967224597931e-01 -2.0044110715389252e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 -8.7447436526417732e-03</internalNodes>
          <leafValues>
            2.3648674786090851e-01 -1.1806893348693848e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 3.7154017481952906e-03</internalNodes>
          <leafValues>
            8.9887365698814392e-02 -3.0552241206169128e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 -2.1472953259944916e-02</internalNodes>
          <leafValues>
            2.5624510645866394e-01 -1.0545165836811066e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -1.7701191245578229e-04</internalNodes>
          <leafValues>
            -2.7154442667961121e-01 9.6733845770359039e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 -2.5562422815710306e-03</internalNodes>
          <leafValues>
            2.4168007075786591e-01 -1.0667572915554047e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 1.2390860170125961e-01</internalNodes>
          <leafValues>
            3.6029390990734100e-02 -6.7040377855300903e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 1.0404795408248901e-02</internalNodes>
          <leafValues>
            -6.7462146282196045e-02 4.1514289379119873e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 -2.3866345873102546e-04</internalNodes>
          <leafValues>
            1.1260689795017242e-01 -2.1994671225547791e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 -3.9088064804673195e-03</internalNodes>
          <leafValues>
            2.5279474258422852e-01 -1.1328008770942688e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 -1.5335273742675781e-01</internalNodes>
          <leafValues>
            -4.9814626574516296e-01 4.5754496008157730e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 5.9514534473419189e-01</internalNodes>
          <leafValues>
            -4.9254812300205231e-02 5.2899193763732910e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 -1.3478772016242146e-03</internalNodes>
          <leafValues>
            2.8058892488479614e-01 -7.7832669019699097e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 -3.1538221519440413e-03</internalNodes>
          <leafValues>
            1.2660211324691772e-01 -1.7008817195892334e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -2.2053185384720564e-03</internalNodes>
          <leafValues>
            2.4217529594898224e-01 -9.6799291670322418e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 -3.4400851000100374e-03</internalNodes>
          <leafValues>
            2.5297847390174866e-01 -8.3036690950393677e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 1.0348367504775524e-03</internalNodes>
          <leafValues>
            5.7030498981475830e-02 -3.9491260051727295e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 6.7409579060040414e-05</internalNodes>
          <leafValues>
            -2.1275766193866730e-01 9.9296830594539642e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 -1.0367704089730978e-03</internalNodes>
          <leafValues>
            2.1582989394664764e-01 -1.0492371767759323e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 4.2300096154212952e-01</internalNodes>
          <leafValues>
            -3.2140579074621201e-02 6.5784651041030884e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 1.3506740797311068e-03</internalNodes>
          <leafValues>
            1.9805884361267090e-01 -9.5807969570159912e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -3.8785696960985661e-04</internalNodes>
          <leafValues>
            1.1416275799274445e-01 -1.9661249220371246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 3.9801642298698425e-02</internalNodes>
          <leafValues>
            2.6545070111751556e-02 -7.3130363225936890e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 3.5837993491441011e-03</internalNodes>
          <leafValues>
            -5.3895540535449982e-02 4.0122771263122559e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 1.1947202682495117e-01</internalNodes>
          <leafValues>
            2.9821835458278656e-02 -7.6631164550781250e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 6.8747922778129578e-03</internalNodes>
          <leafValues>
            2.9453067108988762e-02 -5.0552916526794434e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 -4.1219918057322502e-03</internalNodes>
          <leafValues>
            4.2869678139686584e-01 -4.5344192534685135e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 -2.6982091367244720e-03</internalNodes>
          <leafValues>
            -2.6179379224777222e-01 7.5721830129623413e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 5.5425576865673065e-03</internalNodes>
          <leafValues>
            1.0482140630483627e-01 -1.9281005859375000e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 1.7084802966564894e-03</internalNodes>
          <leafValues>
            -9.3266256153583527e-02 1.9593401253223419e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 -1.3763238675892353e-03</internalNodes>
          <leafValues>
            1.6309745609760284e-01 -1.2188851833343506e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 1.6164563130587339e-03</internalNodes>
          <leafValues>
            -1.0987536609172821e-01 1.9597560167312622e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 3.4119075280614197e-05</internalNodes>
          <leafValues>
            -2.0238031446933746e-01 9.0534150600433350e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 -4.7180676483549178e-04</internalNodes>
          <leafValues>
            1.7935132980346680e-01 -1.0155464708805084e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 -9.2684691771864891e-03</internalNodes>
          <leafValues>
            2.1631892025470734e-01 -8.3767406642436981e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 5.0042167305946350e-02</internalNodes>
          <leafValues>
            2.7505453675985336e-02 -7.0868152379989624e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 2.1852223575115204e-01</internalNodes>
          <leafValues>
            -6.0679934918880463e-02 3.4528607130050659e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -5.6268372572958469e-03</internalNodes>
          <leafValues>
            1.3325372338294983e-01 -1.8730597198009491e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.8477146625518799e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 120 1.6922269016504288e-02</internalNodes>
          <leafValues>
            -1.8726624548435211e-01 5.2473801374435425e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -1.5009773895144463e-02</internalNodes>
          <leafValues>
            3.6501568555831909e-01 -2.2283904254436493e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 -4.3279904639348388e-04</internalNodes>
          <leafValues>
            2.0897839963436127e-01 -3.3059611916542053e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 -5.8875815011560917e-04</internalNodes>
          <leafValues>
            -4.4089472293853760e-01 1.3429392874240875e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 1.0102555155754089e-02</internalNodes>
          <leafValues>
            -1.1810730397701263e-01 4.5151695609092712e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 2.1211267448961735e-03</internalNodes>
          <leafValues>
            -1.3836368918418884e-01 3.2743322849273682e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 -2.9724866617470980e-03</internalNodes>
          <leafValues>
            3.4184420108795166e-01 -1.2061579525470734e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 -1.2195443268865347e-03</internalNodes>
          <leafValues>
            1.5472579002380371e-01 -2.6133102178573608e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 -1.6650497913360596e-02</internalNodes>
          <leafValues>
            3.1678155064582825e-01 -1.3575246930122375e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 -1.5825591981410980e-02</internalNodes>
          <leafValues>
            1.9697774946689606e-01 -2.2858217358589172e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 3.4268036484718323e-01</internalNodes>
          <leafValues>
            -6.5062798559665680e-02 5.8079248666763306e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 -8.1103871343657374e-04</internalNodes>
          <leafValues>
            1.9136470556259155e-01 -1.7158184945583344e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 -5.4060858488082886e-01</internalNodes>
          <leafValues>
            6.6887569427490234e-01 -4.7722283750772476e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 2.1135825663805008e-02</internalNodes>
          <leafValues>
            6.9980673491954803e-02 -4.2623698711395264e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 5.3576929494738579e-03</internalNodes>
          <leafValues>
            -1.4387124776840210e-01 2.2623848915100098e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 7.5568363070487976e-02</internalNodes>
          <leafValues>
            4.0043033659458160e-02 -6.8876779079437256e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 -7.2819041088223457e-03</internalNodes>
          <leafValues>
            2.6220706105232239e-01 -1.0217469930648804e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 1.0561899282038212e-02</internalNodes>
          <leafValues>
            -1.1475442349910736e-01 2.3870852589607239e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 -2.8722859919071198e-02</internalNodes>
          <leafValues>
            -7.3188686370849609e-01 3.6301705986261368e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 1.4768367633223534e-02</internalNodes>
          <leafValues>
            -1.0082212835550308e-01 2.6229354739189148e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 -1.1234844103455544e-02</internalNodes>
          <leafValues>
            2.9343950748443604e-01 -9.6978783607482910e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 -1.2318391352891922e-02</internalNodes>
          <leafValues>
            2.0403669774532318e-01 -1.5936450660228729e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 -1.1732383864000440e-03</internalNodes>
          <leafValues>
            1.8390780687332153e-01 -1.7071229219436646e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 -3.6658413708209991e-02</internalNodes>
          <leafValues>
            -3.8150358200073242e-01 8.5434176027774811e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 -7.1361009031534195e-03</internalNodes>
          <leafValues>
            2.3659732937812805e-01 -1.1969006061553955e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 7.0296628109645098e-05</internalNodes>
          <leafValues>
            9.8517738282680511e-02 -2.9499101638793945e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 9.6065485849976540e-03</internalNodes>
          <leafValues>
            -8.6861111223697662e-02 2.5611183047294617e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 -7.2373198345303535e-03</internalNodes>
          <leafValues>
            2.2850687801837921e-01 -9.8779015243053436e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 1.3539361953735352e-01</internalNodes>
          <leafValues>
            5.0561446696519852e-02 -4.4307196140289307e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 -3.2953411340713501e-02</internalNodes>
          <leafValues>
            -7.1334749460220337e-01 2.9139313846826553e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 3.8914168253540993e-03</internalNodes>
          <leafValues>
            -1.0743767023086548e-01 2.1015048027038574e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 4.9191841483116150e-01</internalNodes>
          <leafValues>
            -4.3294079601764679e-02 5.1672285795211792e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 4.0022656321525574e-02</internalNodes>
          <leafValues>
            4.5953355729579926e-02 -5.1272529363632202e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 -3.8314057746902108e-04</internalNodes>
          <leafValues>
            1.3646937906742096e-01 -1.5381455421447754e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 -4.5116781257092953e-03</internalNodes>
          <leafValues>
            2.2904127836227417e-01 -9.4309188425540924e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 1.4450520393438637e-04</internalNodes>
          <leafValues>
            -2.0731116831302643e-01 9.3460112810134888e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 1.2289076112210751e-03</internalNodes>
          <leafValues>
            9.9341332912445068e-02 -2.4717025458812714e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 -4.4136116048321128e-04</internalNodes>
          <leafValues>
            2.1843332052230835e-01 -1.0471883416175842e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 -2.1441504359245300e-03</internalNodes>
          <leafValues>
            2.0045506954193115e-01 -9.7149610519409180e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 9.7632873803377151e-04</internalNodes>
          <leafValues>
            -1.0188294947147369e-01 2.1122637391090393e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 -7.8483819961547852e-03</internalNodes>
          <leafValues>
            3.7694406509399414e-01 -5.1970332860946655e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 -1.8696364713832736e-04</internalNodes>
          <leafValues>
            -2.5073769688606262e-01 8.2992203533649445e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 4.4860869646072388e-02</internalNodes>
          <leafValues>
            -4.0626544505357742e-02 5.7898807525634766e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 8.1516113132238388e-03</internalNodes>
          <leafValues>
            7.3870889842510223e-02 -3.1055667996406555e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 8.4671418881043792e-04</internalNodes>
          <leafValues>
            -1.1588234454393387e-01 1.7514371871948242e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 8.3125360310077667e-02</internalNodes>
          <leafValues>
            2.3041531443595886e-02 -8.6210989952087402e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 -1.4354691666085273e-04</internalNodes>
          <leafValues>
            1.0819231718778610e-01 -1.6314817965030670e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 -1.8714100588113070e-03</internalNodes>
          <leafValues>
            -2.2666789591312408e-01 7.9618692398071289e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 -8.6667826399207115e-03</internalNodes>
          <leafValues>
            2.3694412410259247e-01 -7.6930820941925049e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 -1.0272971121594310e-03</internalNodes>
          <leafValues>
            1.4671002328395844e-01 -1.2376304715871811e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 -4.8281396739184856e-03</internalNodes>
          <leafValues>
            2.0500630140304565e-01 -9.3944378197193146e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 4.5394587516784668e-01</internalNodes>
          <leafValues>
            -5.6264352053403854e-02 3.4488078951835632e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 -1.2415088713169098e-03</internalNodes>
          <leafValues>
            1.9703932106494904e-01 -9.7895376384258270e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 -3.1767638865858316e-03</internalNodes>
          <leafValues>
            -2.9065376520156860e-01 7.7826909720897675e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 -1.1879891157150269e-02</internalNodes>
          <leafValues>
            5.8785247802734375e-01 -3.3414766192436218e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 8.2103256136178970e-03</internalNodes>
          <leafValues>
            -3.2375771552324295e-02 5.2588921785354614e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 -2.4752529338002205e-02</internalNodes>
          <leafValues>
            5.2615922689437866e-01 -3.2585896551609039e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 1.7154380679130554e-02</internalNodes>
          <leafValues>
            6.0288008302450180e-02 -3.8803601264953613e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 -1.4086475595831871e-02</internalNodes>
          <leafValues>
            1.6142046451568604e-01 -1.1135122179985046e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 -1.2521882308647037e-03</internalNodes>
          <leafValues>
            1.7864319682121277e-01 -8.8480472564697266e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.8620526790618896e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 179 3.5803917795419693e-02</internalNodes>
          <leafValues>
            -1.8264232575893402e-01 5.0677466392517090e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 -1.5116672962903976e-02</internalNodes>
          <leafValues>
            2.9444691538810730e-01 -2.6023337244987488e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 3.8729680818505585e-04</internalNodes>
          <leafValues>
            -3.8823333382606506e-01 1.3957761228084564e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 1.1460192501544952e-01</internalNodes>
          <leafValues>
            4.9005404114723206e-02 -6.8346381187438965e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 2.5949450209736824e-03</internalNodes>
          <leafValues>
            -1.3070723414421082e-01 2.8571531176567078e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 -2.9692533425986767e-03</internalNodes>
          <leafValues>
            3.5033127665519714e-01 -1.2521204352378845e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 -5.5337738245725632e-02</internalNodes>
          <leafValues>
            3.5457465052604675e-01 -9.0944051742553711e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 -6.8844145536422729e-01</internalNodes>
          <leafValues>
            7.3921006917953491e-01 -4.6139992773532867e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 -2.1246612071990967e-01</internalNodes>
          <leafValues>
            -6.3872730731964111e-01 5.4895695298910141e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 -1.5693146269768476e-03</internalNodes>
          <leafValues>
            1.7436955869197845e-01 -2.1030855178833008e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 -4.5164725743234158e-03</internalNodes>
          <leafValues>
            2.4514238536357880e-01 -1.2322670221328735e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 -8.1073853652924299e-04</internalNodes>
          <leafValues>
            1.3178539276123047e-01 -2.3803700506687164e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 -1.8793150782585144e-02</internalNodes>
          <leafValues>
            2.1580581367015839e-01 -1.5504173934459686e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 -3.4444537013769150e-03</internalNodes>
          <leafValues>
            2.3682072758674622e-01 -1.3420194387435913e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 6.3623837195336819e-03</internalNodes>
          <leafValues>
            -7.8173384070396423e-02 3.6506792902946472e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 -4.0398951387032866e-04</internalNodes>
          <leafValues>
            -2.8127259016036987e-01 9.7447931766510010e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 4.1851834394037724e-03</internalNodes>
          <leafValues>
            -1.1769087612628937e-01 2.3130030930042267e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 1.9054284691810608e-01</internalNodes>
          <leafValues>
            3.7527889013290405e-02 -6.8153738975524902e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 2.6733425911515951e-03</internalNodes>
          <leafValues>
            -1.0669893771409988e-01 2.4255363643169403e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 7.0963340112939477e-04</internalNodes>
          <leafValues>
            6.6441096365451813e-02 -4.2078873515129089e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 4.9989577382802963e-03</internalNodes>
          <leafValues>
            -6.5451383590698242e-02 3.8795879483222961e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 -2.5267653167247772e-02</internalNodes>
          <leafValues>
            -6.1842060089111328e-01 3.9308011531829834e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 1.1953087523579597e-02</internalNodes>
          <leafValues>
            -5.9425376355648041e-02 3.9368474483489990e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 -1.1677746661007404e-03</internalNodes>
          <leafValues>
            1.8371368944644928e-01 -1.3394458591938019e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 -2.6373088359832764e-02</internalNodes>
          <leafValues>
            -5.3281182050704956e-01 4.0616594254970551e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 -8.8260862976312637e-03</internalNodes>
          <leafValues>
            5.0987392663955688e-01 -4.3803844600915909e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 -2.8466654475778341e-04</internalNodes>
          <leafValues>
            1.0781868547201157e-01 -2.2003309428691864e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 2.2310232743620872e-03</internalNodes>
          <leafValues>
            -4.4476110488176346e-02 4.8769870400428772e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 3.6321725929155946e-04</internalNodes>
          <leafValues>
            1.5449558198451996e-01 -1.3984245061874390e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 3.3994144760072231e-03</internalNodes>
          <leafValues>
            -5.3409337997436523e-02 4.3937027454376221e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 -2.9641522094607353e-02</internalNodes>
          <leafValues>
            -6.7302531003952026e-01 3.3525094389915466e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 -1.0695574805140495e-02</internalNodes>
          <leafValues>
            3.5897180438041687e-01 -5.9185400605201721e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 -1.2793358182534575e-03</internalNodes>
          <leafValues>
            1.8540900945663452e-01 -9.1924250125885010e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 5.6155794300138950e-04</internalNodes>
          <leafValues>
            7.6618142426013947e-02 -2.6750934123992920e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 -6.4745042473077774e-03</internalNodes>
          <leafValues>
            -3.0300557613372803e-01 5.7635314762592316e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 -1.7480466514825821e-02</internalNodes>
          <leafValues>
            2.7431249618530273e-01 -6.4516298472881317e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 5.6058671325445175e-03</internalNodes>
          <leafValues>
            -1.1864643543958664e-01 1.8594744801521301e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 6.6810712218284607e-02</internalNodes>
          <leafValues>
            3.9238035678863525e-02 -5.4713106155395508e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 1.2475375086069107e-02</internalNodes>
          <leafValues>
            -1.0083410143852234e-01 1.7401206493377686e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 -3.0537785496562719e-03</internalNodes>
          <leafValues>
            1.8117116391658783e-01 -1.0530506819486618e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 -5.0138588994741440e-03</internalNodes>
          <leafValues>
            1.9761192798614502e-01 -9.9816180765628815e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 -1.6069950535893440e-02</internalNodes>
          <leafValues>
            -5.0197935104370117e-01 3.9492819458246231e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 -7.3211104609072208e-04</internalNodes>
          <leafValues>
            1.3760013878345490e-01 -1.4261817932128906e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 1.7657671123743057e-03</internalNodes>
          <leafValues>
            -5.9236619621515274e-02 2.8573966026306152e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 8.8149439543485641e-03</internalNodes>
          <leafValues>
            1.4343854784965515e-01 -1.1738187819719315e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 -3.3765402622520924e-03</internalNodes>
          <leafValues>
            -3.2293060421943665e-01 5.6098505854606628e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 -5.6371325254440308e-01</internalNodes>
          <leafValues>
            -4.1601541638374329e-01 4.0512692183256149e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 2.3008189164102077e-03</internalNodes>
          <leafValues>
            7.6621487736701965e-02 -2.3585529625415802e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 226 -5.3632322698831558e-02</internalNodes>
          <leafValues>
            4.4246634840965271e-01 -4.6584133058786392e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 227 -2.6340432668803260e-05</internalNodes>
          <leafValues>
            9.8566338419914246e-02 -1.7939151823520660e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 -1.5381409786641598e-02</internalNodes>
          <leafValues>
            2.5396704673767090e-01 -7.6774388551712036e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 -1.6018550843000412e-02</internalNodes>
          <leafValues>
            -4.6510848402976990e-01 3.6631692200899124e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 -1.0734890401363373e-01</internalNodes>
          <leafValues>
            -7.9981029033660889e-01 1.6454568132758141e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 231 7.2298259474337101e-03</internalNodes>
          <leafValues>
            -1.0968536883592606e-01 1.8217495083808899e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 7.4402473866939545e-02</internalNodes>
          <leafValues>
            2.4026535451412201e-02 -6.4603304862976074e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 9.3430265784263611e-02</internalNodes>
          <leafValues>
            -4.2286109179258347e-02 4.1381296515464783e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 8.5666626691818237e-03</internalNodes>
          <leafValues>
            -4.4147275388240814e-02 3.1991988420486450e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 3.2448828220367432e-02</internalNodes>
          <leafValues>
            3.5079870373010635e-02 -4.4082167744636536e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 2.6351143606007099e-03</internalNodes>
          <leafValues>
            -1.0618171095848083e-01 1.3924743235111237e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 7.7507883543148637e-04</internalNodes>
          <leafValues>
            1.5644836425781250e-01 -9.9016912281513214e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.7537059783935547e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 238 1.5336738899350166e-02</internalNodes>
          <leafValues>
            -2.1060933172702789e-01 4.8995602130889893e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 1.3312401250004768e-02</internalNodes>
          <leafValues>
            -1.9848170876502991e-01 3.4562736749649048e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 -3.6913355870638043e-05</internalNodes>
          <leafValues>
            1.4573416113853455e-01 -2.8353691101074219e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 -2.5705222506076097e-03</internalNodes>
          <leafValues>
            -3.9342316985130310e-01 1.0033629089593887e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 -1.3915199087932706e-03</internalNodes>
          <leafValues>
            2.8714406490325928e-01 -1.3315130770206451e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 243 5.8739311061799526e-03</internalNodes>
          <leafValues>
            -1.1242421716451645e-01 3.3634871244430542e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 -5.9143966436386108e-01</internalNodes>
          <leafValues>
            6.8578207492828369e-01 -4.4453579932451248e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 -1.0193016380071640e-02</internalNodes>
          <leafValues>
            2.5936821103096008e-01 -1.0141626000404358e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 -1.3129364233464003e-03</internalNodes>
          <leafValues>
            1.8901921808719635e-01 -2.2199043631553650e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 247 -3.1343451701104641e-03</internalNodes>
          <leafValues>
            1.7500917613506317e-01 -1.6571985185146332e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 248 6.8210922181606293e-03</internalNodes>
          <leafValues>
            -7.5550347566604614e-02 4.3003210425376892e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 -9.5683410763740540e-03</internalNodes>
          <leafValues>
            2.4843479692935944e-01 -1.1322382092475891e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 250 6.6817115293815732e-04</internalNodes>
          <leafValues>
            9.1805741190910339e-02 -3.2110989093780518e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 251 -4.6805078163743019e-03</internalNodes>
          <leafValues>
            1.8536522984504700e-01 -1.4240197837352753e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 -4.1817501187324524e-03</internalNodes>
          <leafValues>
            -3.6363053321838379e-01 6.7491844296455383e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 -2.7984508778899908e-03</internalNodes>
          <leafValues>
            1.9981379806995392e-01 -1.2049172073602676e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 4.8809852451086044e-03</internalNodes>
          <leafValues>
            -6.3951224088668823e-02 3.5139906406402588e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 -2.6562316343188286e-03</internalNodes>
          <leafValues>
            2.9028096795082092e-01 -8.2273133099079132e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 -1.1347828432917595e-02</internalNodes>
          <leafValues>
            -5.2354407310485840e-01 4.4936873018741608e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 256 2.6219042483717203e-03</internalNodes>
          <leafValues>
            -9.8389260470867157e-02 2.6384001970291138e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 257 -9.3347728252410889e-03</internalNodes>
          <leafValues>
            2.3932914435863495e-01 -1.0835661739110947e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 4.2272303253412247e-02</internalNodes>
          <leafValues>
            4.8146784305572510e-02 -5.6367588043212891e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 -2.3715361021459103e-03</internalNodes>
          <leafValues>
            1.9743919372558594e-01 -1.1030531674623489e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 260 -2.9453283175826073e-02</internalNodes>
          <leafValues>
            -6.5612381696701050e-01 3.3320382237434387e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 9.2166271060705185e-03</internalNodes>
          <leafValues>
            -6.6887140274047852e-02 3.0870229005813599e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 5.2596218883991241e-02</internalNodes>
          <leafValues>
            3.1634174287319183e-02 -6.8288284540176392e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 -9.8588166292756796e-04</internalNodes>
          <leafValues>
            1.1794826388359070e-01 -1.8228019773960114e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 -3.1168505083769560e-03</internalNodes>
          <leafValues>
            2.2042916715145111e-01 -9.8056361079216003e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 265 -1.8997307866811752e-02</internalNodes>
          <leafValues>
            1.4655710756778717e-01 -1.5846785902976990e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 266 4.3465054035186768e-01</internalNodes>
          <leafValues>
            -3.9790563285350800e-02 5.6501621007919312e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 267 -4.3053003028035164e-03</internalNodes>
          <leafValues>
            2.2071231901645660e-01 -9.0007893741130829e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 -2.7314887847751379e-04</internalNodes>
          <leafValues>
            1.0767773538827896e-01 -1.8090184032917023e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 -2.0577752962708473e-02</internalNodes>
          <leafValues>
            3.0294367671012878e-01 -7.8957438468933105e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 270 2.2346004843711853e-02</internalNodes>
          <leafValues>
            3.5002473741769791e-02 -5.2474343776702881e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 3.7190216779708862e-01</internalNodes>
          <leafValues>
            -6.1579938977956772e-02 2.9433745145797729e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 -1.0415134020149708e-03</internalNodes>
          <leafValues>
            1.7883726954460144e-01 -9.7799941897392273e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 273 -4.8377044731751084e-04</internalNodes>
          <leafValues>
            -2.4819582700729370e-01 7.2687983512878418e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 274 -3.9031391497701406e-04</internalNodes>
          <leafValues>
            1.9414451718330383e-01 -9.6590086817741394e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 275 -1.1089206673204899e-03</internalNodes>
          <leafValues>
            1.9897657632827759e-01 -9.2637047171592712e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 -8.9352478971704841e-04</internalNodes>
          <leafValues>
            -2.7580904960632324e-01 6.5148346126079559e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 -2.5339297950267792e-02</internalNodes>
          <leafValues>
            1.5566706657409668e-01 -1.2604092061519623e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 -1.3272647745907307e-02</internalNodes>
          <leafValues>
            1.8922030925750732e-01 -9.4282083213329315e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 279 -6.9297966547310352e-04</internalNodes>
          <leafValues>
            -2.2911944985389709e-01 6.9550499320030212e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 -1.1975319124758244e-02</internalNodes>
          <leafValues>
            5.2248817682266235e-01 -3.3930249512195587e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 -1.4664091169834137e-02</internalNodes>
          <leafValues>
            -6.1648124456405640e-01 2.9162889346480370e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 282 1.4887891709804535e-02</internalNodes>
          <leafValues>
            -8.7263539433479309e-02 1.9223973155021667e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 283 2.3692436516284943e-02</internalNodes>
          <leafValues>
            3.2161198556423187e-02 -5.3878080844879150e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 284 -1.2067724019289017e-03</internalNodes>
          <leafValues>
            1.8725599348545074e-01 -8.7614715099334717e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 285 -6.4237695187330246e-03</internalNodes>
          <leafValues>
            -4.2570930719375610e-01 3.9192177355289459e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 286 -2.2359350696206093e-03</internalNodes>
          <leafValues>
            1.4798609912395477e-01 -1.1652605980634689e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 287 2.7694363961927593e-04</internalNodes>
          <leafValues>
            1.5969304740428925e-01 -1.0319059342145920e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 288 -2.6353214707341976e-05</internalNodes>
          <leafValues>
            1.0320287197828293e-01 -1.5070538222789764e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 289 4.5514525845646858e-03</internalNodes>
          <leafValues>
            -5.7615287601947784e-02 2.6694935560226440e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 290 7.6930157840251923e-02</internalNodes>
          <leafValues>
            2.6358028873801231e-02 -6.4561635255813599e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 291 1.4339672401547432e-02</internalNodes>
          <leafValues>
            -4.2277611792087555e-02 3.8216131925582886e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 292 -1.1203123722225428e-04</internalNodes>
          <leafValues>
            -2.4813430011272430e-01 6.2917709350585938e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 293 2.2428494412451982e-03</internalNodes>
          <leafValues>
            -7.6665282249450684e-02 2.0351280272006989e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 294 3.4715396165847778e-01</internalNodes>
          <leafValues>
            -4.0251083672046661e-02 3.9823505282402039e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 295 -2.6449100114405155e-03</internalNodes>
          <leafValues>
            2.0172572135925293e-01 -7.3578506708145142e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 296 2.8771778568625450e-02</internalNodes>
          <leafValues>
            4.3163891881704330e-02 -3.7082988023757935e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.9547080993652344e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 297 2.7661193162202835e-02</internalNodes>
          <leafValues>
            -2.0231024920940399e-01 4.8810306191444397e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 298 1.8024498422164470e-04</internalNodes>
          <leafValues>
            1.3947404921054840e-01 -4.2003872990608215e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 299 7.9637188464403152e-03</internalNodes>
          <leafValues>
            -1.5385888516902924e-01 3.4287470579147339e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 300 2.9034234583377838e-02</internalNodes>
          <leafValues>
            7.5750701129436493e-02 -4.4160225987434387e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 301 4.6129435300827026e-02</internalNodes>
          <leafValues>
            -9.3567743897438049e-02 3.0931600928306580e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 302 -7.2816796600818634e-03</internalNodes>
          <leafValues>
            3.0595910549163818e-01 -1.2528067827224731e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 303 -9.3198288232088089e-04</internalNodes>
          <leafValues>
            1.3561584055423737e-01 -2.4876289069652557e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 304 -2.3977148812264204e-03</internalNodes>
          <leafValues>
            -4.2895430326461792e-01 7.7450819313526154e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 305 -2.1801246330142021e-03</internalNodes>
          <leafValues>
            2.1276962757110596e-01 -1.1781764030456543e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 305 3.5025137476623058e-03</internalNodes>
          <leafValues>
            -1.1580148339271545e-01 2.4421027302742004e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 5.7208411395549774e-02</internalNodes>
          <leafValues>
            4.4540435075759888e-02 -5.7694178819656372e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 307 1.5602027997374535e-03</internalNodes>
          <leafValues>
            -9.5582909882068634e-02 2.4620991945266724e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 308 -8.8988225907087326e-03</internalNodes>
          <leafValues>
            1.8501006066799164e-01 -1.1318939924240112e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 309 -1.7633864190429449e-03</internalNodes>
          <leafValues>
            1.9131769239902496e-01 -1.4588132500648499e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 310 -4.6577742323279381e-03</internalNodes>
          <leafValues>
            2.0468772947788239e-01 -1.2314864248037338e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 311 7.5032114982604980e-02</internalNodes>
          <leafValues>
            -5.5234998464584351e-02 4.2414930462837219e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 312 4.3223280459642410e-02</internalNodes>
          <leafValues>
            3.3529981970787048e-02 -6.3851904869079590e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 313 -1.0485027451068163e-03</internalNodes>
          <leafValues>
            2.1219344437122345e-01 -1.0028702020645142e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 314 -3.9777331054210663e-02</internalNodes>
          <leafValues>
            -5.8191704750061035e-01 3.7694029510021210e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 315 5.6406855583190918e-03</internalNodes>
          <leafValues>
            -6.3017733395099640e-02 3.5315892100334167e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 316 -8.6910687969066203e-05</internalNodes>
          <leafValues>
            -2.4387854337692261e-01 8.2914210855960846e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 317 -6.7456448450684547e-03</internalNodes>
          <leafValues>
            2.5659513473510742e-01 -8.0518387258052826e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 318 -1.5310853719711304e-02</internalNodes>
          <leafValues>
            1.4995642006397247e-01 -1.3384824991226196e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 319 -5.2498735021799803e-04</internalNodes>
          <leafValues>
            1.0568087548017502e-01 -1.8358455598354340e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 320 -1.8126703798770905e-04</internalNodes>
          <leafValues>
            1.9659851491451263e-01 -1.2437070161104202e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 321 3.4256633371114731e-03</internalNodes>
          <leafValues>
            -1.0988945513963699e-01 1.7359969019889832e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 322 -3.8217962719500065e-04</internalNodes>
          <leafValues>
            1.1754058301448822e-01 -1.7543481290340424e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 323 2.8817936778068542e-02</internalNodes>
          <leafValues>
            4.8274848610162735e-02 -3.6336827278137207e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 324 -3.1059514731168747e-03</internalNodes>
          <leafValues>
            2.1879687905311584e-01 -8.4847919642925262e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 325 -1.3351878151297569e-02</internalNodes>
          <leafValues>
            -4.2219489812850952e-01 4.1911020874977112e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 326 3.5505171399563551e-03</internalNodes>
          <leafValues>
            -4.8297446221113205e-02 3.5771772265434265e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 327 -6.7979946732521057e-02</internalNodes>
          <leafValues>
            -5.9369343519210815e-01 2.9491711407899857e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 328 8.6403954774141312e-03</internalNodes>
          <leafValues>
            -8.6725704371929169e-02 1.7964369058609009e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 329 -2.7567911893129349e-03</internalNodes>
          <leafValues>
            1.5803179144859314e-01 -1.0319875925779343e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 330 1.6946179792284966e-02</internalNodes>
          <leafValues>
            2.5641629472374916e-02 -5.9943735599517822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 331 1.3520108768716455e-03</internalNodes>
          <leafValues>
            5.4054465144872665e-02 -2.7000868320465088e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 332 4.1820251941680908e-01</internalNodes>
          <leafValues>
            -2.9849760234355927e-02 4.8818415403366089e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 333 -1.1518909595906734e-03</internalNodes>
          <leafValues>
            1.6541577875614166e-01 -8.8280417025089264e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 334 -4.3711643666028976e-03</internalNodes>
          <leafValues>
            -2.4698173999786377e-01 6.0069888830184937e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 335 4.2400199919939041e-02</internalNodes>
          <leafValues>
            1.3744985684752464e-02 -9.4429743289947510e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 336 1.2001005234196782e-03</internalNodes>
          <leafValues>
            -7.4442163109779358e-02 1.9370186328887939e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 337 -7.3072832310572267e-04</internalNodes>
          <leafValues>
            9.2450380325317383e-02 -1.5630841255187988e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 338 -3.3984018955379725e-03</internalNodes>
          <leafValues>
            2.0842778682708740e-01 -6.9060780107975006e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 339 -1.0185132268816233e-03</internalNodes>
          <leafValues>
            -2.3622998595237732e-01 6.2535196542739868e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 340 8.6267488077282906e-03</internalNodes>
          <leafValues>
            -5.4528914391994476e-02 2.8480824828147888e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 341 -1.2628025375306606e-02</internalNodes>
          <leafValues>
            -4.5234927535057068e-01 3.5828463733196259e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 342 5.3604170680046082e-02</internalNodes>
          <leafValues>
            -5.7993251830339432e-02 2.6531752943992615e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 343 -2.3035258054733276e-03</internalNodes>
          <leafValues>
            1.7939859628677368e-01 -7.9138934612274170e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 344 1.6221195459365845e-02</internalNodes>
          <leafValues>
            2.4996386840939522e-02 -5.8646959066390991e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 345 -3.5779911559075117e-03</internalNodes>
          <leafValues>
            -2.0218278467655182e-01 6.5654002130031586e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 346 -7.4037574231624603e-03</internalNodes>
          <leafValues>
            1.9600129127502441e-01 -7.4803359806537628e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 347 -9.5295649953186512e-04</internalNodes>
          <leafValues>
            1.5404525399208069e-01 -9.1334789991378784e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 -9.2189505696296692e-02</internalNodes>
          <leafValues>
            1.7582929134368896e-01 -8.5350878536701202e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 349 -9.3347247457131743e-04</internalNodes>
          <leafValues>
            1.4293935894966125e-01 -1.1902412772178650e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 350 -1.3185266871005297e-03</internalNodes>
          <leafValues>
            2.5159937143325806e-01 -6.8181365728378296e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 351 1.4797357143834233e-03</internalNodes>
          <leafValues>
            7.2598129510879517e-02 -2.3015892505645752e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 339 3.6136584822088480e-03</internalNodes>
          <leafValues>
            3.6810468882322311e-02 -3.8166299462318420e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 352 -7.4061481282114983e-03</internalNodes>
          <leafValues>
            1.4485763013362885e-01 -9.8372347652912140e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 353 2.2858339361846447e-03</internalNodes>
          <leafValues>
            7.7771782875061035e-02 -1.7387983202934265e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 354 2.7535539120435715e-03</internalNodes>
          <leafValues>
            -5.6324359029531479e-02 2.7050867676734924e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.5677005052566528e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 355 2.3566452786326408e-02</internalNodes>
          <leafValues>
            -1.7884549498558044e-01 4.5712274312973022e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 356 -8.6827166378498077e-03</internalNodes>
          <leafValues>
            2.9399672150611877e-01 -1.6975103318691254e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 357 -4.6927336370572448e-05</internalNodes>
          <leafValues>
            -3.5967525839805603e-01 1.0001382231712341e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 1.2266680598258972e-02</internalNodes>
          <leafValues>
            9.3785196542739868e-02 -4.0963825583457947e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 358 -1.1162751354277134e-02</internalNodes>
          <leafValues>
            2.9812407493591309e-01 -1.1941192299127579e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 359 -8.4121948480606079e-01</internalNodes>
          <leafValues>
            8.2395398616790771e-01 -3.5108476877212524e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 360 -8.8309193961322308e-04</internalNodes>
          <leafValues>
            1.5163446962833405e-01 -2.1673436462879181e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 361 -5.9661131352186203e-02</internalNodes>
          <leafValues>
            -5.3007644414901733e-01 5.2844282239675522e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 362 -2.2260067053139210e-03</internalNodes>
          <leafValues>
            2.7519729733467102e-01 -1.0261353105306625e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 363 9.4422325491905212e-04</internalNodes>
          <leafValues>
            -1.0094036906957626e-01 2.7444392442703247e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 364 2.2051155567169189e-01</internalNodes>
          <leafValues>
            5.3014665842056274e-02 -5.1773619651794434e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 365 -2.9681085143238306e-03</internalNodes>
          <leafValues>
            3.0073875188827515e-01 -8.7915204465389252e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 366 1.8352759070694447e-03</internalNodes>
          <leafValues>
            -5.6562751531600952e-02 3.7865230441093445e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 367 -1.3565674424171448e-01</internalNodes>
          <leafValues>
            -6.8364858627319336e-01 3.6714624613523483e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 368 1.0056968778371811e-02</internalNodes>
          <leafValues>
            -7.8608743846416473e-02 3.1609588861465454e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 369 -3.1160339131020010e-04</internalNodes>
          <leafValues>
            1.0541065037250519e-01 -2.1409128606319427e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 370 -4.9926331266760826e-03</internalNodes>
          <leafValues>
            1.8919631838798523e-01 -1.1721815168857574e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 371 3.3805996645241976e-03</internalNodes>
          <leafValues>
            -8.7751060724258423e-02 2.2857952117919922e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 372 -1.2402503052726388e-03</internalNodes>
          <leafValues>
            1.4020441472530365e-01 -1.5615282952785492e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 373 -1.7308121547102928e-02</internalNodes>
          <leafValues>
            2.6912966370582581e-01 -7.3514409363269806e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 374 -1.3161417096853256e-02</internalNodes>
          <leafValues>
            -5.0244140625000000e-01 3.9821777492761612e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 375 -1.3148120045661926e-01</internalNodes>
          <leafValues>
            -6.0358792543411255e-01 3.1403034925460815e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 376 6.5491005778312683e-02</internalNodes>
          <leafValues>
            3.3054981380701065e-02 -4.4335514307022095e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 377 2.2811025381088257e-01</internalNodes>
          <leafValues>
            -4.6924006193876266e-02 4.1461598873138428e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 378 -2.8953023720532656e-03</internalNodes>
          <leafValues>
            2.4846881628036499e-01 -7.0202291011810303e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 379 -1.9345054402947426e-02</internalNodes>
          <leafValues>
            2.0070710778236389e-01 -8.9599132537841797e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 380 -9.6484634559601545e-04</internalNodes>
          <leafValues>
            1.2972868978977203e-01 -1.4749352633953094e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 381 2.7209384366869926e-02</internalNodes>
          <leafValues>
            3.9753805845975876e-02 -4.4642090797424316e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 382 6.8392814137041569e-04</internalNodes>
          <leafValues>
            4.9306321889162064e-02 -3.2126757502555847e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 383 -4.4323196634650230e-03</internalNodes>
          <leafValues>
            -2.0153848826885223e-01 8.3022639155387878e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 384 -1.6434416174888611e-03</internalNodes>
          <leafValues>
            2.4385493993759155e-01 -7.2416745126247406e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 385 2.7430653572082520e-02</internalNodes>
          <leafValues>
            2.5565912947058678e-02 -6.3966530561447144e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 386 7.4267309904098511e-01</internalNodes>
          <leafValues>
            -3.0760001391172409e-02 5.7773411273956299e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 387 2.0246100611984730e-03</internalNodes>
          <leafValues>
            -7.0251286029815674e-02 2.3035849630832672e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 388 4.4949389994144440e-03</internalNodes>
          <leafValues>
            -8.2367248833179474e-02 1.8987703323364258e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 389 9.6936672925949097e-03</internalNodes>
          <leafValues>
            5.2508708089590073e-02 -3.4735846519470215e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 390 -3.9599770680069923e-03</internalNodes>
          <leafValues>
            1.1598791182041168e-01 -1.2506042420864105e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 391 -2.0266338251531124e-03</internalNodes>
          <leafValues>
            1.8123352527618408e-01 -9.5400631427764893e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 392 -3.7440398335456848e-01</internalNodes>
          <leafValues>
            -8.3635056018829346e-01 1.8641853705048561e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 393 8.5695601999759674e-02</internalNodes>
          <leafValues>
            1.6722543165087700e-02 -7.3219192028045654e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 394 -2.3288261145353317e-02</internalNodes>
          <leafValues>
            2.6508796215057373e-01 -6.3263706862926483e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 395 -1.6682615969330072e-03</internalNodes>
          <leafValues>
            1.5099927783012390e-01 -1.0327274352312088e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 396 -7.1239680051803589e-02</internalNodes>
          <leafValues>
            -7.0795780420303345e-01 2.4349244311451912e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 397 -5.5347704328596592e-03</internalNodes>
          <leafValues>
            3.3290818333625793e-01 -4.9091331660747528e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 398 -3.0454366933554411e-03</internalNodes>
          <leafValues>
            3.0165928602218628e-01 -4.8688292503356934e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 399 -4.9398065311834216e-04</internalNodes>
          <leafValues>
            1.4051161706447601e-01 -1.1596295982599258e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 400 1.6078237444162369e-02</internalNodes>
          <leafValues>
            -6.5664798021316528e-02 2.3358659446239471e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 401 -2.1005804592277855e-04</internalNodes>
          <leafValues>
            -2.2902697324752808e-01 7.7340789139270782e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 402 1.7497207969427109e-02</internalNodes>
          <leafValues>
            3.3996596932411194e-02 -4.0889889001846313e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 403 -4.8964330926537514e-04</internalNodes>
          <leafValues>
            9.0392872691154480e-02 -1.5681688487529755e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 404 -5.9282882139086723e-03</internalNodes>
          <leafValues>
            4.4895938038825989e-01 -3.3950500190258026e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 405 1.2330571189522743e-02</internalNodes>
          <leafValues>
            -5.2700523287057877e-02 2.6499849557876587e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 406 1.3141549425199628e-04</internalNodes>
          <leafValues>
            6.8675160408020020e-02 -2.1222612261772156e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 407 -5.7033081538975239e-03</internalNodes>
          <leafValues>
            1.8932405114173889e-01 -7.5105056166648865e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 408 1.3205122202634811e-02</internalNodes>
          <leafValues>
            3.6853298544883728e-02 -4.1281479597091675e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 409 -3.0428182799369097e-04</internalNodes>
          <leafValues>
            1.7570076882839203e-01 -8.6260475218296051e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 410 -3.1314199441112578e-04</internalNodes>
          <leafValues>
            -2.4089100956916809e-01 6.5515689551830292e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 411 -3.3094093203544617e-02</internalNodes>
          <leafValues>
            4.4949182868003845e-01 -4.2066343128681183e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 412 -9.8881428129971027e-04</internalNodes>
          <leafValues>
            2.3362663388252258e-01 -6.6881611943244934e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 413 4.4811129570007324e-01</internalNodes>
          <leafValues>
            -2.5783192366361618e-02 5.7220733165740967e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.6715363264083862e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 414 2.0121224224567413e-02</internalNodes>
          <leafValues>
            -1.9336944818496704e-01 4.4638493657112122e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 415 -7.6246373355388641e-03</internalNodes>
          <leafValues>
            3.8727545738220215e-01 -1.3969020545482635e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 416 -5.8216706383973360e-04</internalNodes>
          <leafValues>
            1.3518507778644562e-01 -2.6281857490539551e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 417 -5.2673560567200184e-03</internalNodes>
          <leafValues>
            3.5157993435859680e-01 -1.1271831393241882e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 418 6.3819987699389458e-03</internalNodes>
          <leafValues>
            -9.3761503696441650e-02 3.2484441995620728e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 419 -1.1533391661942005e-03</internalNodes>
          <leafValues>
            -4.6156054735183716e-01 6.7713439464569092e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 420 4.1184779256582260e-03</internalNodes>
          <leafValues>
            -8.6487129330635071e-02 3.6024564504623413e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 421 -4.2529059574007988e-03</internalNodes>
          <leafValues>
            2.4460226297378540e-01 -1.2350827455520630e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -2.7676374884322286e-05</internalNodes>
          <leafValues>
            1.0100295394659042e-01 -3.2528251409530640e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 422 -1.6826456412672997e-03</internalNodes>
          <leafValues>
            2.2636592388153076e-01 -1.2724319100379944e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 423 5.3818882443010807e-03</internalNodes>
          <leafValues>
            -8.8726349174976349e-02 2.3899404704570770e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 424 5.3147763013839722e-02</internalNodes>
          <leafValues>
            4.1465528309345245e-02 -5.1594668626785278e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 425 1.7164382734335959e-04</internalNodes>
          <leafValues>
            1.6740848124027252e-01 -1.2135130167007446e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 426 -5.9579021763056517e-04</internalNodes>
          <leafValues>
            1.6451235115528107e-01 -1.8994763493537903e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 427 1.0204164683818817e-01</internalNodes>
          <leafValues>
            3.4871917217969894e-02 -5.8311676979064941e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 428 1.1103482684120536e-03</internalNodes>
          <leafValues>
            -7.8801050782203674e-02 2.5394150614738464e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 429 7.5105085968971252e-02</internalNodes>
          <leafValues>
            3.0729196965694427e-02 -6.0004878044128418e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 430 3.6948136985301971e-02</internalNodes>
          <leafValues>
            3.0095215886831284e-02 -5.3667616844177246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 431 -3.1944694928824902e-03</internalNodes>
          <leafValues>
            1.8438985943794250e-01 -1.0506512969732285e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 432 4.4828024692833424e-03</internalNodes>
          <leafValues>
            -8.3484202623367310e-02 2.2658236324787140e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 433 -2.1895379759371281e-03</internalNodes>
          <leafValues>
            -2.3840013146400452e-01 7.9081572592258453e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 434 1.2125857174396515e-02</internalNodes>
          <leafValues>
            4.6085663139820099e-02 -4.5361676812171936e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 435 4.2922300100326538e-01</internalNodes>
          <leafValues>
            -4.9790117889642715e-02 3.9652079343795776e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 436 -3.9508221670985222e-03</internalNodes>
          <leafValues>
            1.8132962286472321e-01 -1.2747593224048615e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 437 -3.7120641209185123e-03</internalNodes>
          <leafValues>
            2.0567555725574493e-01 -1.0737508535385132e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 438 -4.9818031489849091e-02</internalNodes>
          <leafValues>
            1.3394577801227570e-01 -1.3902801275253296e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 439 2.2209804505109787e-02</internalNodes>
          <leafValues>
            -6.1843920499086380e-02 3.2419312000274658e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 440 1.9640245591290295e-04</internalNodes>
          <leafValues>
            8.2816123962402344e-02 -2.2983096539974213e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 441 -4.4856490567326546e-03</internalNodes>
          <leafValues>
            4.0388652682304382e-01 -4.6817459166049957e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 442 -1.0178887285292149e-02</internalNodes>
          <leafValues>
            1.7918531596660614e-01 -9.0989381074905396e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 443 -1.0536851361393929e-02</internalNodes>
          <leafValues>
            -5.1136380434036255e-01 3.6311842501163483e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 444 -1.3013053685426712e-03</internalNodes>
          <leafValues>
            1.8106611073017120e-01 -9.9029488861560822e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 445 8.2331895828247070e-03</internalNodes>
          <leafValues>
            -9.9723674356937408e-02 1.7544631659984589e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 446 -1.4511663466691971e-02</internalNodes>
          <leafValues>
            -4.5067939162254333e-01 3.9929378777742386e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 447 3.2735008280724287e-03</internalNodes>
          <leafValues>
            6.0798775404691696e-02 -2.7119046449661255e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 448 5.7765265228226781e-04</internalNodes>
          <leafValues>
            -1.4128285646438599e-01 1.4930768311023712e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 449 3.7317514419555664e-02</internalNodes>
          <leafValues>
            -6.3810259103775024e-02 2.7068847417831421e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 450 -7.3162117041647434e-03</internalNodes>
          <leafValues>
            -2.4917382001876831e-01 6.0679983347654343e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 451 -9.1480411356315017e-04</internalNodes>
          <leafValues>
            2.0419414341449738e-01 -7.5076267123222351e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 452 -1.9086259417235851e-03</internalNodes>
          <leafValues>
            1.2130334973335266e-01 -1.2268583476543427e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 453 1.7412245273590088e-01</internalNodes>
          <leafValues>
            -5.2191767841577530e-02 3.1641674041748047e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 454 -2.9214069945737720e-04</internalNodes>
          <leafValues>
            1.6295790672302246e-01 -9.4254374504089355e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 455 2.5149133056402206e-02</internalNodes>
          <leafValues>
            2.2962911054491997e-02 -6.1428481340408325e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 456 -3.2425665995106101e-04</internalNodes>
          <leafValues>
            1.2938381731510162e-01 -1.0993517190217972e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 457 -3.0186390504240990e-03</internalNodes>
          <leafValues>
            1.7096237838268280e-01 -8.3847276866436005e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 458 -8.7996618822216988e-04</internalNodes>
          <leafValues>
            1.1906722933053970e-01 -1.1841367930173874e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 459 -3.7040695315226912e-04</internalNodes>
          <leafValues>
            1.3300740718841553e-01 -9.8103068768978119e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 460 -2.2888246923685074e-02</internalNodes>
          <leafValues>
            -8.3906126022338867e-01 1.5677299350500107e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 9.3737347051501274e-03</internalNodes>
          <leafValues>
            -5.0308175384998322e-02 2.9034245014190674e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 461 -7.4487989768385887e-03</internalNodes>
          <leafValues>
            -2.1879655122756958e-01 5.8503914624452591e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 462 -1.3710076455026865e-03</internalNodes>
          <leafValues>
            1.9016142189502716e-01 -7.3913790285587311e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 463 1.7470417078584433e-03</internalNodes>
          <leafValues>
            4.7437608242034912e-02 -2.7172905206680298e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 464 3.7420567125082016e-02</internalNodes>
          <leafValues>
            -3.5386729985475540e-02 4.2889055609703064e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 465 -1.1708470992743969e-04</internalNodes>
          <leafValues>
            1.1375104635953903e-01 -1.9061055779457092e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 466 7.8723765909671783e-03</internalNodes>
          <leafValues>
            -7.1256153285503387e-02 1.9601202011108398e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 467 -3.5741781175602227e-05</internalNodes>
          <leafValues>
            1.7123980820178986e-01 -9.8594836890697479e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 468 -3.0668464023619890e-04</internalNodes>
          <leafValues>
            8.5826471447944641e-02 -1.6227687895298004e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 469 6.1385622248053551e-03</internalNodes>
          <leafValues>
            3.6767199635505676e-02 -3.6092880368232727e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 470 1.9755527377128601e-02</internalNodes>
          <leafValues>
            -1.7145885154604912e-02 8.4527510404586792e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 471 9.4262522179633379e-04</internalNodes>
          <leafValues>
            -8.5340760648250580e-02 1.4858379960060120e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.6584508419036865e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 472 4.4364291243255138e-03</internalNodes>
          <leafValues>
            -2.0200841128826141e-01 4.0755814313888550e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 473 -1.7748851329088211e-02</internalNodes>
          <leafValues>
            3.0318862199783325e-01 -1.8850134313106537e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 474 2.6762741617858410e-04</internalNodes>
          <leafValues>
            9.8701335489749908e-02 -3.4702399373054504e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 475 3.3667723182588816e-03</internalNodes>
          <leafValues>
            -1.0299941897392273e-01 3.7537455558776855e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 476 1.2719340622425079e-02</internalNodes>
          <leafValues>
            -1.0980506986379623e-01 4.2427644133567810e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 477 2.4450281634926796e-03</internalNodes>
          <leafValues>
            -7.1045286953449249e-02 3.5382953286170959e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 -3.3049457706511021e-03</internalNodes>
          <leafValues>
            2.2773307561874390e-01 -1.1695167422294617e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 478 -9.5253618201240897e-04</internalNodes>
          <leafValues>
            1.3441573083400726e-01 -2.1653299033641815e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 479 -3.0726838856935501e-02</internalNodes>
          <leafValues>
            -5.5146944522857666e-01 4.4334679841995239e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 480 -1.1556998360902071e-03</internalNodes>
          <leafValues>
            2.8306248784065247e-01 -9.5189251005649567e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 481 2.3863069713115692e-02</internalNodes>
          <leafValues>
            7.0123597979545593e-02 -3.9100244641304016e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 482 1.7430093139410019e-03</internalNodes>
          <leafValues>
            -9.4224214553833008e-02 2.9320460557937622e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 483 -1.1993354186415672e-02</internalNodes>
          <leafValues>
            1.4373670518398285e-01 -1.4460025727748871e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 484 9.4271255657076836e-03</internalNodes>
          <leafValues>
            -1.0673476755619049e-01 2.4189968407154083e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 485 -1.4979898929595947e-01</internalNodes>
          <leafValues>
            -5.6710475683212280e-01 3.9218466728925705e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 486 -1.2565212324261665e-02</internalNodes>
          <leafValues>
            2.8452971577644348e-01 -7.8675985336303711e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 487 -1.1192483827471733e-02</internalNodes>
          <leafValues>
            3.3174377679824829e-01 -6.2771156430244446e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 488 2.0391444559209049e-04</internalNodes>
          <leafValues>
            9.1105662286281586e-02 -2.7928113937377930e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 489 6.9058723747730255e-03</internalNodes>
          <leafValues>
            -1.0083083063364029e-01 2.4504616856575012e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 490 4.5824635028839111e-01</internalNodes>
          <leafValues>
            -3.3368524163961411e-02 5.4157382249832153e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 491 4.0403734892606735e-02</internalNodes>
          <leafValues>
            3.7794530391693115e-02 -5.8624577522277832e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 492 1.7405033577233553e-03</internalNodes>
          <leafValues>
            -9.9536269903182983e-02 1.9722920656204224e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 493 -1.7605321481823921e-03</internalNodes>
          <leafValues>
            2.4014000594615936e-01 -7.1155205368995667e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 494 8.0967409303411841e-05</internalNodes>
          <leafValues>
            -2.4880553781986237e-01 6.8453423678874969e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 495 2.6217609411105514e-04</internalNodes>
          <leafValues>
            1.5631406009197235e-01 -1.0979129374027252e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 496 -7.5102958362549543e-04</internalNodes>
          <leafValues>
            1.2508466839790344e-01 -1.8553134799003601e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 497 -4.5739553752355278e-04</internalNodes>
          <leafValues>
            1.0957822203636169e-01 -1.6653132438659668e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 498 1.2226884812116623e-01</internalNodes>
          <leafValues>
            2.3844363167881966e-02 -6.8743693828582764e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 499 1.8076982814818621e-03</internalNodes>
          <leafValues>
            -9.4615839421749115e-02 1.7966270446777344e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 500 2.6241061277687550e-03</internalNodes>
          <leafValues>
            -3.9983786642551422e-02 3.7869137525558472e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 501 -1.7338530160486698e-03</internalNodes>
          <leafValues>
            1.6349491477012634e-01 -9.0048149228096008e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 502 -1.9681585952639580e-02</internalNodes>
          <leafValues>
            -4.8570957779884338e-01 3.0524384230375290e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 503 -9.6351364627480507e-03</internalNodes>
          <leafValues>
            2.0236141979694366e-01 -7.1127906441688538e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 504 4.4323563575744629e-01</internalNodes>
          <leafValues>
            -4.5147079974412918e-02 3.3900758624076843e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 505 -3.8464518729597330e-04</internalNodes>
          <leafValues>
            1.7998981475830078e-01 -8.1728488206863403e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 506 -7.2279684245586395e-03</internalNodes>
          <leafValues>
            1.8291923403739929e-01 -8.2150220870971680e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 507 7.4717833194881678e-04</internalNodes>
          <leafValues>
            1.2575419247150421e-01 -1.2198834866285324e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 508 -1.7165418248623610e-03</internalNodes>
          <leafValues>
            1.5918710827827454e-01 -1.2566819787025452e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 509 1.2195259332656860e-02</internalNodes>
          <leafValues>
            2.5302918627858162e-02 -5.8060652017593384e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 510 1.3516035396605730e-03</internalNodes>
          <leafValues>
            5.3132861852645874e-02 -2.4971655011177063e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 511 1.4506081060972065e-04</internalNodes>
          <leafValues>
            1.6481602191925049e-01 -9.3479230999946594e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 512 7.6254969462752342e-03</internalNodes>
          <leafValues>
            -7.2536468505859375e-02 2.2884963452816010e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 513 -9.2419236898422241e-02</internalNodes>
          <leafValues>
            -6.6011548042297363e-01 2.2320035845041275e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 514 -2.2620966192334890e-03</internalNodes>
          <leafValues>
            2.4366056919097900e-01 -6.4998306334018707e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 515 -4.0362691506743431e-03</internalNodes>
          <leafValues>
            -2.4660594761371613e-01 6.2405429780483246e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 516 1.6716357786208391e-03</internalNodes>
          <leafValues>
            -9.1509014368057251e-02 1.5579083561897278e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 517 -9.4621628522872925e-04</internalNodes>
          <leafValues>
            8.8487453758716583e-02 -1.7396178841590881e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 518 -1.5507746487855911e-02</internalNodes>
          <leafValues>
            2.5674006342887878e-01 -5.3557522594928741e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 519 4.6480188029818237e-04</internalNodes>
          <leafValues>
            1.1844281107187271e-01 -1.2024173140525818e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 520 8.2351500168442726e-03</internalNodes>
          <leafValues>
            -3.8141805678606033e-02 4.2499992251396179e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 521 -1.8633373081684113e-02</internalNodes>
          <leafValues>
            -4.4973662495613098e-01 3.6467887461185455e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 522 -2.8770074248313904e-01</internalNodes>
          <leafValues>
            6.7116671800613403e-01 -2.2732244804501534e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 523 3.3279776107519865e-04</internalNodes>
          <leafValues>
            -1.8607573211193085e-01 9.2247441411018372e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 524 3.6131113767623901e-02</internalNodes>
          <leafValues>
            1.8609987571835518e-02 -7.0103687047958374e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 525 -1.2111687101423740e-03</internalNodes>
          <leafValues>
            1.8659597635269165e-01 -7.2229161858558655e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 526 -8.5013877833262086e-04</internalNodes>
          <leafValues>
            1.3106174767017365e-01 -1.1471837759017944e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 527 3.4595642238855362e-02</internalNodes>
          <leafValues>
            2.0448643714189529e-02 -6.0242438316345215e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 528 2.1317626815289259e-03</internalNodes>
          <leafValues>
            -6.1152044683694839e-02 2.1160177886486053e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 529 3.8882255554199219e-02</internalNodes>
          <leafValues>
            2.1312059834599495e-02 -6.6095095872879028e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 530 4.2960181832313538e-02</internalNodes>
          <leafValues>
            1.5280522406101227e-02 -6.9462162256240845e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.5500147342681885e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 531 2.7663275599479675e-02</internalNodes>
          <leafValues>
            -1.8956804275512695e-01 3.7764072418212891e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 532 -1.8378915265202522e-02</internalNodes>
          <leafValues>
            2.6767569780349731e-01 -1.9825373589992523e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 533 -1.0337891289964318e-03</internalNodes>
          <leafValues>
            -4.5061230659484863e-01 7.3308862745761871e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 534 -2.8988059610128403e-02</internalNodes>
          <leafValues>
            3.9801397919654846e-01 -8.5667848587036133e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 535 -5.4168105125427246e-01</internalNodes>
          <leafValues>
            5.6993150711059570e-01 -6.2422107905149460e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 536 1.8724491819739342e-03</internalNodes>
          <leafValues>
            -6.2135402113199234e-02 4.0413045883178711e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 537 -2.0877472124993801e-03</internalNodes>
          <leafValues>
            3.7520161271095276e-01 -7.2596006095409393e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 538 3.1951419077813625e-03</internalNodes>
          <leafValues>
            -1.0004107654094696e-01 2.6085293292999268e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 538 -2.1950504742562771e-03</internalNodes>
          <leafValues>
            2.2496892511844635e-01 -1.0587306320667267e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 539 3.1464274972677231e-02</internalNodes>
          <leafValues>
            5.9702489525079727e-02 -3.7441146373748779e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 540 1.7929953173734248e-04</internalNodes>
          <leafValues>
            -2.5561293959617615e-01 8.9069388806819916e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 541 3.6042872816324234e-03</internalNodes>
          <leafValues>
            -8.7894082069396973e-02 2.3611716926097870e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 542 -2.2701479028910398e-03</internalNodes>
          <leafValues>
            1.9218073785305023e-01 -1.1711774021387100e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 543 -8.7235085666179657e-03</internalNodes>
          <leafValues>
            1.8487410247325897e-01 -1.4824178814888000e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 544 -1.8110087141394615e-02</internalNodes>
          <leafValues>
            -3.7781757116317749e-01 5.4833158850669861e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 528 5.6408364325761795e-03</internalNodes>
          <leafValues>
            -5.4467037320137024e-02 3.8505449891090393e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 545 3.7495768629014492e-03</internalNodes>
          <leafValues>
            -7.9470105469226837e-02 2.7853497862815857e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 546 -7.9103503376245499e-03</internalNodes>
          <leafValues>
            1.4554649591445923e-01 -1.3631835579872131e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 547 -3.1353649683296680e-03</internalNodes>
          <leafValues>
            2.8426522016525269e-01 -6.4940743148326874e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 548 5.7473834604024887e-03</internalNodes>
          <leafValues>
            5.9467993676662445e-02 -3.0072945356369019e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 549 -1.7547288443893194e-03</internalNodes>
          <leafValues>
            1.4964489638805389e-01 -1.1732020229101181e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 550 -2.3015472106635571e-03</internalNodes>
          <leafValues>
            3.6248689889907837e-01 -4.9209419637918472e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 551 7.8104145824909210e-02</internalNodes>
          <leafValues>
            3.3780965954065323e-02 -5.1613217592239380e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 552 -9.0051774168387055e-04</internalNodes>
          <leafValues>
            1.1599884927272797e-01 -1.5359587967395782e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 553 -1.7232501413673162e-03</internalNodes>
          <leafValues>
            2.2924576699733734e-01 -6.8835407495498657e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 554 -2.2614868357777596e-03</internalNodes>
          <leafValues>
            -3.8887235522270203e-01 3.9314094930887222e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 4.5509743690490723e-01</internalNodes>
          <leafValues>
            -4.4976416975259781e-02 3.5065102577209473e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 555 1.5704793622717261e-03</internalNodes>
          <leafValues>
            1.4915600419044495e-01 -1.1041028052568436e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 556 -6.0364883393049240e-03</internalNodes>
          <leafValues>
            2.9250404238700867e-01 -5.5058870464563370e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 557 4.2931534349918365e-02</internalNodes>
          <leafValues>
            3.0825825408101082e-02 -4.8489427566528320e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 558 -1.3697573915123940e-02</internalNodes>
          <leafValues>
            -3.7079006433486938e-01 3.9614200592041016e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 559 -1.1180588975548744e-02</internalNodes>
          <leafValues>
            5.7448518276214600e-01 -2.9608897864818573e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 560 5.4017326328903437e-04</internalNodes>
          <leafValues>
            5.8255963027477264e-02 -3.1937369704246521e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 561 -5.4774708114564419e-03</internalNodes>
          <leafValues>
            1.1849966645240784e-01 -1.4167313277721405e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 562 1.3804554939270020e-02</internalNodes>
          <leafValues>
            -6.7466244101524353e-02 2.6036009192466736e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 563 -8.8126100599765778e-03</internalNodes>
          <leafValues>
            2.2114095091819763e-01 -7.7541321516036987e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 564 -8.9443448814563453e-05</internalNodes>
          <leafValues>
            8.7631277740001678e-02 -1.8821479380130768e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 565 8.8836895301938057e-03</internalNodes>
          <leafValues>
            -6.4416259527206421e-02 2.9884967207908630e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 566 6.7752171307802200e-03</internalNodes>
          <leafValues>
            -5.3612604737281799e-02 3.3942654728889465e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 567 -1.3918927288614213e-04</internalNodes>
          <leafValues>
            -2.0427902042865753e-01 8.5778750479221344e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 568 -5.4801832884550095e-03</internalNodes>
          <leafValues>
            2.0559127628803253e-01 -7.3699176311492920e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 569 1.0951677104458213e-03</internalNodes>
          <leafValues>
            8.5858054459095001e-02 -1.7461255192756653e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 570 3.6113807000219822e-03</internalNodes>
          <leafValues>
            -8.0077707767486572e-02 1.7723821103572845e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 571 -1.5583747066557407e-02</internalNodes>
          <leafValues>
            -4.7649735212326050e-01 3.1111979857087135e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 572 -9.3350987881422043e-03</internalNodes>
          <leafValues>
            -1.6718837618827820e-01 7.9549230635166168e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 573 -1.5085900202393532e-02</internalNodes>
          <leafValues>
            1.8015508353710175e-01 -9.1933429241180420e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 574 2.1015349775552750e-02</internalNodes>
          <leafValues>
            3.1511519104242325e-02 -4.7919422388076782e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 575 -2.2895510774105787e-03</internalNodes>
          <leafValues>
            3.5155180096626282e-01 -4.3507821857929230e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 576 6.3430462032556534e-03</internalNodes>
          <leafValues>
            -3.7538256496191025e-02 3.5529410839080811e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 577 -2.7066379785537720e-01</internalNodes>
          <leafValues>
            -7.7878034114837646e-01 1.6875036060810089e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 578 -8.4433052688837051e-04</internalNodes>
          <leafValues>
            1.7502352595329285e-01 -7.1455776691436768e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 579 -1.9100325182080269e-02</internalNodes>
          <leafValues>
            -5.9215152263641357e-01 2.0759440958499908e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 580 -1.7663948528934270e-04</internalNodes>
          <leafValues>
            1.4872302114963531e-01 -8.2643650472164154e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 581 2.3498893715441227e-03</internalNodes>
          <leafValues>
            5.5763501673936844e-02 -2.3642453551292419e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 582 -1.2869272381067276e-02</internalNodes>
          <leafValues>
            2.5859540700912476e-01 -4.8177324235439301e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 583 3.5291090607643127e-03</internalNodes>
          <leafValues>
            2.8103346005082130e-02 -4.3032461404800415e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 584 6.4918454736471176e-03</internalNodes>
          <leafValues>
            -2.5232255458831787e-02 4.7584494948387146e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 585 3.7343025207519531e-01</internalNodes>
          <leafValues>
            -2.9715787619352341e-02 3.8403812050819397e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 586 -9.0106520801782608e-03</internalNodes>
          <leafValues>
            3.3403789997100830e-01 -3.5585079342126846e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 587 2.8881852049380541e-03</internalNodes>
          <leafValues>
            -1.0860206186771393e-01 1.1646024137735367e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.2875363826751709e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 588 1.3389015570282936e-02</internalNodes>
          <leafValues>
            -1.6576573252677917e-01 3.9911159873008728e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 589 -3.9871528744697571e-02</internalNodes>
          <leafValues>
            3.3309185504913330e-01 -1.4163163304328918e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 590 -5.3279672283679247e-04</internalNodes>
          <leafValues>
            1.2894146144390106e-01 -2.6874613761901855e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 591 2.2499589249491692e-03</internalNodes>
          <leafValues>
            -1.0935529321432114e-01 2.8659614920616150e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 592 2.5235349312424660e-03</internalNodes>
          <leafValues>
            -8.0281056463718414e-02 3.6924061179161072e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 593 -8.1978347152471542e-03</internalNodes>
          <leafValues>
            2.5574350357055664e-01 -9.4213284552097321e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 594 -3.3074750099331141e-03</internalNodes>
          <leafValues>
            2.0679408311843872e-01 -1.3198168575763702e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 595 2.6157923042774200e-02</internalNodes>
          <leafValues>
            5.2309691905975342e-02 -5.0747418403625488e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 596 -8.3653058391064405e-04</internalNodes>
          <leafValues>
            -3.2684245705604553e-01 6.9660656154155731e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 597 6.3962920103222132e-04</internalNodes>
          <leafValues>
            -9.5463007688522339e-02 2.5725427269935608e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 598 5.1528364419937134e-03</internalNodes>
          <leafValues>
            -7.3986671864986420e-02 2.7388185262680054e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 599 -4.6531050466001034e-03</internalNodes>
          <leafValues>
            1.8074084818363190e-01 -1.5497826039791107e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 600 1.7053675651550293e-01</internalNodes>
          <leafValues>
            3.2715622335672379e-02 -6.5844565629959106e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 601 -3.4354471135884523e-03</internalNodes>
          <leafValues>
            3.1854826211929321e-01 -5.8768689632415771e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 602 -2.2550625726580620e-02</internalNodes>
          <leafValues>
            1.4552590250968933e-01 -1.2551173567771912e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 603 -1.0939503554254770e-03</internalNodes>
          <leafValues>
            1.9263277947902679e-01 -1.1369935423135757e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 604 -3.7372251972556114e-03</internalNodes>
          <leafValues>
            1.5662966668605804e-01 -1.1222403496503830e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 605 2.5956009048968554e-03</internalNodes>
          <leafValues>
            1.4161494374275208e-01 -1.3473923504352570e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 4.6726667881011963e-01</internalNodes>
          <leafValues>
            -5.1815308630466461e-02 4.2973601818084717e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 606 -2.7048266492784023e-03</internalNodes>
          <leafValues>
            2.7780586481094360e-01 -5.8197539299726486e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 607 1.5045639884192497e-04</internalNodes>
          <leafValues>
            -2.0456078648567200e-01 9.0069256722927094e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 608 1.5301928855478764e-02</internalNodes>
          <leafValues>
            -7.8260898590087891e-02 2.2406987845897675e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 609 1.0627166926860809e-01</internalNodes>
          <leafValues>
            2.5724081322550774e-02 -6.8931853771209717e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 610 -5.6806020438671112e-03</internalNodes>
          <leafValues>
            3.1561627984046936e-01 -5.1915280520915985e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 611 -1.1241734772920609e-01</internalNodes>
          <leafValues>
            -5.8539897203445435e-01 3.0336344614624977e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 612 -4.1684426367282867e-02</internalNodes>
          <leafValues>
            -4.3271270394325256e-01 3.4252308309078217e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 613 1.2111087562516332e-03</internalNodes>
          <leafValues>
            6.3360296189785004e-02 -2.3092000186443329e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 614 1.1527003720402718e-02</internalNodes>
          <leafValues>
            -3.9376355707645416e-02 3.9837867021560669e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 615 4.5511074364185333e-02</internalNodes>
          <leafValues>
            3.7053011357784271e-02 -4.3476536870002747e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 616 -1.2535165250301361e-01</internalNodes>
          <leafValues>
            -4.5068356394767761e-01 2.9346298426389694e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 617 -4.0726307779550552e-03</internalNodes>
          <leafValues>
            3.2683822512626648e-01 -5.1151711493730545e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 618 2.5343608576804399e-03</internalNodes>
          <leafValues>
            -5.2132036536931992e-02 2.7305674552917480e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 619 -3.5387524403631687e-03</internalNodes>
          <leafValues>
            1.4164540171623230e-01 -1.0363257676362991e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 620 -3.8516144268214703e-03</internalNodes>
          <leafValues>
            1.9608882069587708e-01 -7.7375009655952454e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 621 -1.1029614135622978e-02</internalNodes>
          <leafValues>
            -3.4189343452453613e-01 4.4507034122943878e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 622 -4.6193100512027740e-02</internalNodes>
          <leafValues>
            5.1370495557785034e-01 -2.9121909290552139e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 623 -2.6404677191749215e-04</internalNodes>
          <leafValues>
            1.0174756497144699e-01 -1.7342174053192139e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 624 -3.7422569002956152e-03</internalNodes>
          <leafValues>
            1.8016377091407776e-01 -8.6958490312099457e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 625 4.9815617967396975e-04</internalNodes>
          <leafValues>
            6.2389042228460312e-02 -2.5111719965934753e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 626 -3.7722671404480934e-03</internalNodes>
          <leafValues>
            -2.1721746027469635e-01 7.2177603840827942e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 627 -1.1552781797945499e-03</internalNodes>
          <leafValues>
            1.9003890454769135e-01 -8.3555899560451508e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 628 4.4559562206268311e-01</internalNodes>
          <leafValues>
            -2.3931628093123436e-02 5.7736384868621826e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 629 -1.3088579289615154e-03</internalNodes>
          <leafValues>
            2.0851445198059082e-01 -5.8703929185867310e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 630 -3.2407787512056530e-04</internalNodes>
          <leafValues>
            8.1988632678985596e-02 -1.5464533865451813e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 631 1.6480688005685806e-02</internalNodes>
          <leafValues>
            -3.6392398178577423e-02 4.2239087820053101e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 629 6.8921060301363468e-04</internalNodes>
          <leafValues>
            -7.3949985206127167e-02 1.7646910250186920e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 632 -1.7715450376272202e-02</internalNodes>
          <leafValues>
            -4.2306244373321533e-01 3.2528575509786606e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 633 8.1615373492240906e-03</internalNodes>
          <leafValues>
            -3.4755967557430267e-02 4.0416333079338074e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 634 -1.5075913397595286e-03</internalNodes>
          <leafValues>
            -4.0008312463760376e-01 3.6224640905857086e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 635 -1.5277925413101912e-03</internalNodes>
          <leafValues>
            1.2597970664501190e-01 -1.0065150260925293e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 636 -8.1385540962219238e-01</internalNodes>
          <leafValues>
            -6.3099467754364014e-01 2.1459804847836494e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 637 3.7411686207633466e-05</internalNodes>
          <leafValues>
            7.1997158229351044e-02 -1.8178667128086090e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 638 1.2513890396803617e-03</internalNodes>
          <leafValues>
            1.6190758347511292e-01 -1.0121230781078339e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 639 3.8916304707527161e-02</internalNodes>
          <leafValues>
            -6.9936305284500122e-02 2.0572628080844879e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 640 1.4516133815050125e-02</internalNodes>
          <leafValues>
            2.7674539014697075e-02 -4.5872795581817627e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 641 3.1856745481491089e-03</internalNodes>
          <leafValues>
            -1.0286537557840347e-01 1.2401318550109863e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 642 2.1308947354555130e-02</internalNodes>
          <leafValues>
            5.9786576777696609e-02 -2.4640715122222900e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 643 -1.1670187115669250e-02</internalNodes>
          <leafValues>
            1.7964005470275879e-01 -7.7105805277824402e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 644 -4.2239660397171974e-03</internalNodes>
          <leafValues>
            -2.4681031703948975e-01 6.1779856681823730e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 645 -7.6243951916694641e-02</internalNodes>
          <leafValues>
            3.4922316670417786e-01 -4.2633887380361557e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.3996008634567261e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 646 2.3217119276523590e-02</internalNodes>
          <leafValues>
            -2.0353573560714722e-01 4.8352733254432678e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 647 4.7414069995284081e-03</internalNodes>
          <leafValues>
            -9.6112892031669617e-02 4.5779594779014587e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 648 -6.9145530462265015e-02</internalNodes>
          <leafValues>
            3.4139531850814819e-01 -9.3806505203247070e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 649 -3.2925312407314777e-03</internalNodes>
          <leafValues>
            2.3189197480678558e-01 -1.4257238805294037e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 650 -9.8681822419166565e-04</internalNodes>
          <leafValues>
            2.0194227993488312e-01 -1.4800290763378143e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 651 3.1618573702871799e-03</internalNodes>
          <leafValues>
            -1.0076630860567093e-01 2.6550528407096863e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 652 -1.2892993167042732e-02</internalNodes>
          <leafValues>
            -4.3638589978218079e-01 5.4300282150506973e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 -1.9357078708708286e-03</internalNodes>
          <leafValues>
            2.3413497209548950e-01 -9.5022648572921753e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 653 -6.2636320944875479e-04</internalNodes>
          <leafValues>
            2.3869453370571136e-01 -8.2641996443271637e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 654 -1.9567871466279030e-02</internalNodes>
          <leafValues>
            -5.0370126962661743e-01 4.1229411959648132e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 655 -1.5450697392225266e-03</internalNodes>
          <leafValues>
            1.0060707479715347e-01 -1.9609139859676361e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 391 1.0476217139512300e-03</internalNodes>
          <leafValues>
            1.9778686761856079e-01 -1.1004636436700821e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 656 1.0934867896139622e-02</internalNodes>
          <leafValues>
            -1.0033161193132401e-01 2.2333228588104248e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 657 2.0605672150850296e-02</internalNodes>
          <leafValues>
            4.0625054389238358e-02 -5.0141048431396484e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 658 2.0079896785318851e-03</internalNodes>
          <leafValues>
            -7.9070664942264557e-02 2.6532256603240967e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 659 -3.4985516685992479e-04</internalNodes>
          <leafValues>
            1.2567587196826935e-01 -1.5367908775806427e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 660 -1.2527698650956154e-02</internalNodes>
          <leafValues>
            2.3391047120094299e-01 -7.8984998166561127e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 661 1.6718457639217377e-01</internalNodes>
          <leafValues>
            3.1495492905378342e-02 -5.6429415941238403e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 662 2.2297543473541737e-03</internalNodes>
          <leafValues>
            4.6547230333089828e-02 -3.4402480721473694e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 663 -7.5935886707156897e-04</internalNodes>
          <leafValues>
            1.6226650774478912e-01 -1.1588157713413239e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 664 3.0370645225048065e-02</internalNodes>
          <leafValues>
            -6.2601365149021149e-02 3.0607253313064575e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 665 6.7073196172714233e-02</internalNodes>
          <leafValues>
            -4.5359376817941666e-02 4.1149327158927917e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 666 -1.2032308150082827e-03</internalNodes>
          <leafValues>
            1.1483468860387802e-01 -1.9915235042572021e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 667 -3.5066292621195316e-03</internalNodes>
          <leafValues>
            2.9918673634529114e-01 -6.3278324902057648e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 668 9.0653970837593079e-02</internalNodes>
          <leafValues>
            2.7538536116480827e-02 -6.6618788242340088e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 669 9.0821385383605957e-03</internalNodes>
          <leafValues>
            -1.3152229785919189e-01 1.6781851649284363e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 670 -3.1478742603212595e-03</internalNodes>
          <leafValues>
            -4.8819717764854431e-01 3.6693438887596130e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 671 -1.4815566828474402e-03</internalNodes>
          <leafValues>
            2.0570154488086700e-01 -7.0808097720146179e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 672 9.2877988936379552e-04</internalNodes>
          <leafValues>
            3.8867037743330002e-02 -3.7304860353469849e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 673 9.2636253684759140e-03</internalNodes>
          <leafValues>
            -6.9083981215953827e-02 2.1044299006462097e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 674 4.5269787311553955e-01</internalNodes>
          <leafValues>
            -3.1920906156301498e-02 4.6703761816024780e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 675 9.1857404913753271e-04</internalNodes>
          <leafValues>
            1.6959595680236816e-01 -1.0595336556434631e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 676 -3.2345128711313009e-03</internalNodes>
          <leafValues>
            1.8881094455718994e-01 -9.7538061439990997e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 677 -5.8215655386447906e-02</internalNodes>
          <leafValues>
            1.6241712868213654e-01 -1.1680885404348373e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 678 1.4483490958809853e-03</internalNodes>
          <leafValues>
            1.1717455089092255e-01 -1.3945253193378448e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 679 4.7674360685050488e-03</internalNodes>
          <leafValues>
            -3.4793090075254440e-02 4.5579981803894043e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 680 5.0917891785502434e-03</internalNodes>
          <leafValues>
            5.3092349320650101e-02 -3.2767480611801147e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 681 -6.8682497367262840e-03</internalNodes>
          <leafValues>
            1.9365130364894867e-01 -8.1652417778968811e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 682 3.5482265055179596e-02</internalNodes>
          <leafValues>
            2.8959009796380997e-02 -5.6852418184280396e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 683 -1.2419717386364937e-03</internalNodes>
          <leafValues>
            2.1721698343753815e-01 -6.4765900373458862e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -2.9640938155353069e-03</internalNodes>
          <leafValues>
            -3.4533196687698364e-01 4.1790645569562912e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 684 -1.3911281712353230e-02</internalNodes>
          <leafValues>
            -7.3614507913589478e-01 1.6927899792790413e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 685 -1.3133576139807701e-03</internalNodes>
          <leafValues>
            2.0794634521007538e-01 -6.4000084996223450e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 686 -2.4718761444091797e-02</internalNodes>
          <leafValues>
            -6.2322431802749634e-01 2.0080512389540672e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 687 4.0310300886631012e-02</internalNodes>
          <leafValues>
            1.3805336318910122e-02 -7.2756373882293701e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 688 -4.1026528924703598e-04</internalNodes>
          <leafValues>
            -2.4850156903266907e-01 4.5234072953462601e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 689 -3.6616070428863168e-04</internalNodes>
          <leafValues>
            1.5553757548332214e-01 -7.9671137034893036e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 690 -8.6094010621309280e-03</internalNodes>
          <leafValues>
            1.8527612090110779e-01 -6.2233593314886093e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 691 4.8375102877616882e-01</internalNodes>
          <leafValues>
            -2.1106939762830734e-02 5.7742655277252197e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 692 1.9260026514530182e-02</internalNodes>
          <leafValues>
            -9.4542562961578369e-02 1.3148245215415955e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 693 -6.3374274759553373e-05</internalNodes>
          <leafValues>
            1.2497709691524506e-01 -1.0558544844388962e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 694 -1.0079538915306330e-03</internalNodes>
          <leafValues>
            1.5582846105098724e-01 -8.4814153611660004e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 695 -1.3851328985765576e-03</internalNodes>
          <leafValues>
            1.3982813060283661e-01 -1.0237561911344528e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 696 2.3030526936054230e-03</internalNodes>
          <leafValues>
            7.4778616428375244e-02 -1.7087081074714661e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 697 -2.0907120779156685e-02</internalNodes>
          <leafValues>
            1.7858597636222839e-01 -8.5517570376396179e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 698 -1.2446973472833633e-02</internalNodes>
          <leafValues>
            -1.8113513290882111e-01 9.7529925405979156e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 699 -2.4765031412243843e-02</internalNodes>
          <leafValues>
            3.1513646245002747e-01 -3.8846626877784729e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 700 9.9207296443637460e-05</internalNodes>
          <leafValues>
            6.7935004830360413e-02 -2.1412397921085358e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 701 1.1941550672054291e-01</internalNodes>
          <leafValues>
            -2.4925196543335915e-02 5.5896520614624023e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 702 1.0430282913148403e-02</internalNodes>
          <leafValues>
            -5.3539697080850601e-02 2.3393595218658447e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.2753243446350098e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 703 -8.3529663085937500e-01</internalNodes>
          <leafValues>
            7.1700525283813477e-01 -5.6486926972866058e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 704 -1.6969166463240981e-03</internalNodes>
          <leafValues>
            1.6340984404087067e-01 -2.2074246406555176e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 705 -2.3051863536238670e-02</internalNodes>
          <leafValues>
            3.4105581045150757e-01 -1.0386253148317337e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 706 2.7777314186096191e-01</internalNodes>
          <leafValues>
            -6.8333715200424194e-02 4.5714062452316284e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 707 -1.1873300536535680e-04</internalNodes>
          <leafValues>
            9.8649010062217712e-02 -2.7364125847816467e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 708 -1.8483784049749374e-02</internalNodes>
          <leafValues>
            1.9633272290229797e-01 -1.0952699929475784e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 709 -1.0639954358339310e-02</internalNodes>
          <leafValues>
            1.6614183783531189e-01 -1.6112206876277924e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 710 -4.4403197534848005e-05</internalNodes>
          <leafValues>
            1.0577598214149475e-01 -2.0282782614231110e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 711 1.2632959987968206e-03</internalNodes>
          <leafValues>
            -6.4105048775672913e-02 3.2864236831665039e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 712 -3.2939023803919554e-03</internalNodes>
          <leafValues>
            3.2695174217224121e-01 -6.1198644340038300e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 713 -1.8354923231527209e-03</internalNodes>
          <leafValues>
            -4.3264821171760559e-01 4.7244966030120850e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 714 -5.3043169900774956e-03</internalNodes>
          <leafValues>
            3.7507408857345581e-01 -5.2928071469068527e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 715 -3.2865628600120544e-04</internalNodes>
          <leafValues>
            1.4335721731185913e-01 -1.2385389208793640e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 716 2.5322823785245419e-03</internalNodes>
          <leafValues>
            6.6833488643169403e-02 -2.7251204848289490e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 717 -1.8911874294281006e-01</internalNodes>
          <leafValues>
            -8.4111398458480835e-01 1.9734799861907959e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 718 -3.1906759832054377e-03</internalNodes>
          <leafValues>
            2.1073995530605316e-01 -7.8248217701911926e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 719 3.5122513771057129e-01</internalNodes>
          <leafValues>
            -2.9709886759519577e-02 5.2919292449951172e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 720 2.5228920858353376e-03</internalNodes>
          <leafValues>
            -1.1333033442497253e-01 1.6108992695808411e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 721 4.9871645867824554e-02</internalNodes>
          <leafValues>
            2.1064534783363342e-02 -8.2085472345352173e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 722 -1.3708424754440784e-02</internalNodes>
          <leafValues>
            -5.2972972393035889e-01 2.4801218882203102e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 723 -1.8321431707590818e-03</internalNodes>
          <leafValues>
            2.0859184861183167e-01 -7.8405328094959259e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 724 8.6576497415080667e-04</internalNodes>
          <leafValues>
            1.4367567002773285e-01 -1.0520102828741074e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 725 1.9340506987646222e-03</internalNodes>
          <leafValues>
            -7.7067613601684570e-02 2.3522844910621643e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 726 1.0662184096872807e-02</internalNodes>
          <leafValues>
            2.6893457397818565e-02 -5.8785837888717651e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 727 5.6066107749938965e-01</internalNodes>
          <leafValues>
            -3.3348191529512405e-02 4.9307999014854431e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 728 6.5723313018679619e-03</internalNodes>
          <leafValues>
            -4.5183062553405762e-02 3.0786335468292236e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 729 3.6531060934066772e-02</internalNodes>
          <leafValues>
            3.4671023488044739e-02 -4.4019535183906555e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 4.2848201701417565e-04</internalNodes>
          <leafValues>
            5.7767778635025024e-02 -2.3800943791866302e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 730 -4.1935993358492851e-03</internalNodes>
          <leafValues>
            1.7452684044837952e-01 -8.1811167299747467e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 731 -2.0961141213774681e-02</internalNodes>
          <leafValues>
            1.0944420844316483e-01 -1.4201164245605469e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 732 -2.3890337906777859e-03</internalNodes>
          <leafValues>
            1.8729643523693085e-01 -6.9036670029163361e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 579 -2.2363871335983276e-02</internalNodes>
          <leafValues>
            -7.0493638515472412e-01 1.9535219296813011e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 733 -5.4658735170960426e-03</internalNodes>
          <leafValues>
            5.3066003322601318e-01 -2.6349831372499466e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 734 6.8608589936047792e-04</internalNodes>
          <leafValues>
            5.5119160562753677e-02 -2.4953669309616089e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 735 1.1669293744489551e-03</internalNodes>
          <leafValues>
            -8.4589958190917969e-02 1.6306550800800323e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 736 -5.7976860553026199e-03</internalNodes>
          <leafValues>
            1.9537304341793060e-01 -7.5676105916500092e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 737 2.1940896287560463e-02</internalNodes>
          <leafValues>
            3.1433604657649994e-02 -5.1880681514739990e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 738 -1.8645534873940051e-04</internalNodes>
          <leafValues>
            1.1248635500669479e-01 -1.2295498698949814e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 739 1.2138428166508675e-02</internalNodes>
          <leafValues>
            -4.6645645052194595e-02 2.9755288362503052e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 740 -5.7271579280495644e-03</internalNodes>
          <leafValues>
            -2.2678156197071075e-01 5.9540793299674988e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 741 -3.9903316646814346e-03</internalNodes>
          <leafValues>
            1.7911142110824585e-01 -7.5012184679508209e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 742 -7.4990669963881373e-04</internalNodes>
          <leafValues>
            1.7071552574634552e-01 -1.0395356267690659e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 743 1.5675585716962814e-02</internalNodes>
          <leafValues>
            -7.0969432592391968e-02 2.3226468265056610e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 744 2.9439784586429596e-02</internalNodes>
          <leafValues>
            1.9608689472079277e-02 -7.8952866792678833e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 745 2.7648836374282837e-02</internalNodes>
          <leafValues>
            2.8952332213521004e-02 -3.9769467711448669e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 746 -1.3431620318442583e-03</internalNodes>
          <leafValues>
            2.1216104924678802e-01 -6.5737426280975342e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 747 2.5480074808001518e-02</internalNodes>
          <leafValues>
            1.7838805913925171e-02 -7.4554395675659180e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 748 2.7218058705329895e-02</internalNodes>
          <leafValues>
            1.7285788431763649e-02 -6.2188678979873657e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 749 -7.4173975735902786e-03</internalNodes>
          <leafValues>
            1.4319191873073578e-01 -8.5044130682945251e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 749 5.9884088113903999e-03</internalNodes>
          <leafValues>
            -9.6543729305267334e-02 1.5838564932346344e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 750 3.2090097665786743e-02</internalNodes>
          <leafValues>
            1.4471881091594696e-02 -8.5798603296279907e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 751 3.1800027936697006e-02</internalNodes>
          <leafValues>
            1.7995892092585564e-02 -5.4199528694152832e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 752 -1.2876732507720590e-03</internalNodes>
          <leafValues>
            2.0219705998897552e-01 -6.2904231250286102e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 753 -1.4117981772869825e-03</internalNodes>
          <leafValues>
            1.4559370279312134e-01 -8.6745806038379669e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 754 -8.7778288871049881e-03</internalNodes>
          <leafValues>
            -3.4468513727188110e-01 3.5606615245342255e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 755 -6.4326962456107140e-03</internalNodes>
          <leafValues>
            1.6563980281352997e-01 -7.2183549404144287e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 756 2.7398212114349008e-04</internalNodes>
          <leafValues>
            -1.2911224365234375e-01 9.4940640032291412e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 757 1.8397435778751969e-03</internalNodes>
          <leafValues>
            4.6312119811773300e-02 -2.8866416215896606e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 758 -1.0499877855181694e-02</internalNodes>
          <leafValues>
            -4.7971868515014648e-01 2.4494841694831848e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 759 2.4118064902722836e-03</internalNodes>
          <leafValues>
            -8.9931316673755646e-02 1.6635039448738098e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.2154442071914673e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 760 2.9697397723793983e-02</internalNodes>
          <leafValues>
            -1.7427349090576172e-01 3.6863693594932556e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 761 -6.0436226427555084e-02</internalNodes>
          <leafValues>
            4.2290428280830383e-01 -8.6555480957031250e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 762 8.7523914407938719e-04</internalNodes>
          <leafValues>
            -3.1067964434623718e-01 1.0336963087320328e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 763 4.3999128974974155e-03</internalNodes>
          <leafValues>
            -7.5056843459606171e-02 3.2894471287727356e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 764 3.9713592268526554e-03</internalNodes>
          <leafValues>
            -8.1937126815319061e-02 3.1108069419860840e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 765 -1.6216957941651344e-02</internalNodes>
          <leafValues>
            -4.1293752193450928e-01 5.3187906742095947e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 766 -1.8869002815335989e-03</internalNodes>
          <leafValues>
            3.2503512501716614e-01 -7.0700965821743011e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 767 1.4286506921052933e-03</internalNodes>
          <leafValues>
            8.6902722716331482e-02 -2.4792918562889099e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 768 -8.7840249761939049e-03</internalNodes>
          <leafValues>
            1.9549855589866638e-01 -1.1198003590106964e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 769 2.6847037952393293e-03</internalNodes>
          <leafValues>
            -1.0318455100059509e-01 2.2348904609680176e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 770 -1.5242018271237612e-03</internalNodes>
          <leafValues>
            1.7786680161952972e-01 -1.1745384335517883e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 771 5.6201733648777008e-02</internalNodes>
          <leafValues>
            3.0446261167526245e-02 -6.2643057107925415e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 772 2.3993363138288260e-03</internalNodes>
          <leafValues>
            -1.2097726762294769e-01 1.7686626315116882e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 773 -1.8260111100971699e-03</internalNodes>
          <leafValues>
            1.9932964444160461e-01 -1.0138420015573502e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 774 -2.0306403748691082e-03</internalNodes>
          <leafValues>
            1.5766632556915283e-01 -1.2925119698047638e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 775 3.2271295785903931e-02</internalNodes>
          <leafValues>
            2.4502279236912727e-02 -7.2155952453613281e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 776 7.3975704610347748e-02</internalNodes>
          <leafValues>
            3.1545590609312057e-02 -4.6168103814125061e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 777 -2.3679353296756744e-02</internalNodes>
          <leafValues>
            3.3174040913581848e-01 -5.0861865282058716e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 778 -2.0966568961739540e-02</internalNodes>
          <leafValues>
            -4.2068356275558472e-01 4.1402421891689301e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 779 -5.5279940366744995e-01</internalNodes>
          <leafValues>
            6.3466995954513550e-01 -2.9233813285827637e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 780 2.7203662320971489e-03</internalNodes>
          <leafValues>
            -6.1713416129350662e-02 2.7116897702217102e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 781 1.2139730155467987e-02</internalNodes>
          <leafValues>
            3.1868830323219299e-02 -5.3330338001251221e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 782 2.5916835293173790e-02</internalNodes>
          <leafValues>
            2.6858689263463020e-02 -5.4172158241271973e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 783 -3.1453515402972698e-03</internalNodes>
          <leafValues>
            2.7078595757484436e-01 -5.5177282541990280e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 784 -2.3954539210535586e-04</internalNodes>
          <leafValues>
            1.6855475306510925e-01 -8.8259980082511902e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 785 1.4018949866294861e-01</internalNodes>
          <leafValues>
            3.2783299684524536e-02 -4.5445737242698669e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 786 -5.6961192749440670e-03</internalNodes>
          <leafValues>
            2.4175947904586792e-01 -6.8585775792598724e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 787 1.4218444703146815e-03</internalNodes>
          <leafValues>
            3.0084572732448578e-02 -5.2700459957122803e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 788 -5.7518198445905000e-05</internalNodes>
          <leafValues>
            -2.3606382310390472e-01 5.8305654674768448e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 789 2.1559186279773712e-02</internalNodes>
          <leafValues>
            -8.0798648297786713e-02 2.0916232466697693e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 790 -1.2418016791343689e-02</internalNodes>
          <leafValues>
            1.5708100795745850e-01 -9.0967431664466858e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 791 4.7202757559716702e-03</internalNodes>
          <leafValues>
            -4.8457920551300049e-02 3.1798139214515686e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 792 2.0945244468748569e-03</internalNodes>
          <leafValues>
            4.2764749377965927e-02 -3.7773644924163818e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 793 1.0911549441516399e-02</internalNodes>
          <leafValues>
            2.4345003068447113e-02 -5.5754685401916504e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 794 -1.5303001273423433e-03</internalNodes>
          <leafValues>
            2.4372275173664093e-01 -6.4441643655300140e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 795 -2.8587323613464832e-03</internalNodes>
          <leafValues>
            2.0627404749393463e-01 -7.2492040693759918e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 796 -1.0699760168790817e-03</internalNodes>
          <leafValues>
            -2.9029065370559692e-01 5.9618238359689713e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 797 2.3832537699490786e-03</internalNodes>
          <leafValues>
            -7.0730395615100861e-02 2.4112141132354736e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 798 9.9487304687500000e-03</internalNodes>
          <leafValues>
            -4.7761667519807816e-02 2.9363059997558594e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 799 1.6137862578034401e-02</internalNodes>
          <leafValues>
            2.3227103054523468e-02 -6.0214793682098389e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 800 -5.8129429817199707e-03</internalNodes>
          <leafValues>
            1.5453614294528961e-01 -8.8220395147800446e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 801 3.8920812308788300e-02</internalNodes>
          <leafValues>
            1.3322727382183075e-01 -1.2448809295892715e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 802 5.5357831716537476e-01</internalNodes>
          <leafValues>
            -2.4675063788890839e-02 6.3322973251342773e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 803 -4.4583290815353394e-02</internalNodes>
          <leafValues>
            2.9288366436958313e-01 -4.3727397918701172e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 804 2.8346166945993900e-03</internalNodes>
          <leafValues>
            -8.0683119595050812e-02 1.7444708943367004e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 805 -3.0621485784649849e-03</internalNodes>
          <leafValues>
            2.1764937043190002e-01 -5.9274945408105850e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 806 -5.0323794130235910e-04</internalNodes>
          <leafValues>
            -3.6351004242897034e-01 3.7461366504430771e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 807 1.6146726906299591e-02</internalNodes>
          <leafValues>
            4.1324645280838013e-02 -2.8646796941757202e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 808 1.5293236076831818e-01</internalNodes>
          <leafValues>
            -2.2683693096041679e-02 5.6304210424423218e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 809 1.5698061324656010e-03</internalNodes>
          <leafValues>
            -4.7206263989210129e-02 2.5857508182525635e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 -7.2602019645273685e-04</internalNodes>
          <leafValues>
            -2.4634744226932526e-01 5.7485833764076233e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 810 -2.4634089641040191e-05</internalNodes>
          <leafValues>
            8.4460251033306122e-02 -1.6025939583778381e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 811 -9.3509757425636053e-04</internalNodes>
          <leafValues>
            1.4382104575634003e-01 -8.4368966519832611e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 812 -1.0404742788523436e-03</internalNodes>
          <leafValues>
            1.7228710651397705e-01 -7.4165575206279755e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 813 8.6663069669157267e-04</internalNodes>
          <leafValues>
            -7.6080031692981720e-02 1.5742042660713196e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 814 -1.7387259751558304e-02</internalNodes>
          <leafValues>
            -2.6308345794677734e-01 4.8161283135414124e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 815 -1.3567529618740082e-02</internalNodes>
          <leafValues>
            3.7110799551010132e-01 -3.2147012650966644e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 816 9.9606690928339958e-03</internalNodes>
          <leafValues>
            6.6242761909961700e-02 -1.8259942531585693e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 817 -1.7179501010105014e-03</internalNodes>
          <leafValues>
            1.6139525175094604e-01 -6.9770999252796173e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 818 5.4572120308876038e-02</internalNodes>
          <leafValues>
            1.7772924154996872e-02 -6.6395288705825806e-01</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          11 8 6 16 -1.</_>
        <_>
          11 16 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 7 8 7 -1.</_>
        <_>
          21 7 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 14 5 -1.</_>
        <_>
          7 19 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 18 14 6 -1.</_>
        <_>
          17 18 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 8 8 -1.</_>
        <_>
          7 18 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 9 14 -1.</_>
        <_>
          3 18 9 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 8 2 -1.</_>
        <_>
          6 0 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 12 6 -1.</_>
        <_>
          17 5 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 18 12 -1.</_>
        <_>
          12 16 6 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 18 11 6 -1.</_>
        <_>
          7 21 11 3 2.</_></rects>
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
          2 0 22 1 -1.</_>
        <_>
          13 0 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 18 6 -1.</_>
        <_>
          8 7 6 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 4 10 -1.</_>
        <_>
          3 7 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 21 6 -1.</_>
        <_>
          11 10 7 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 23 12 2 -1.</_>
        <_>
          19 23 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 3 6 -1.</_>
        <_>
          14 7 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 12 16 -1.</_>
        <_>
          8 5 4 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 15 2 -1.</_>
        <_>
          8 12 15 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 16 15 9 -1.</_>
        <_>
          13 16 5 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 1 2 5 -1.</_>
        <_>
          22 1 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 12 1 -1.</_>
        <_>
          13 0 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 16 3 -1.</_>
        <_>
          9 5 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 21 7 4 -1.</_>
        <_>
          2 23 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 24 6 -1.</_>
        <_>
          8 9 8 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 12 17 -1.</_>
        <_>
          11 3 4 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 15 15 -1.</_>
        <_>
          8 15 15 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 14 10 -1.</_>
        <_>
          11 4 7 5 2.</_>
        <_>
          18 9 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 12 23 -1.</_>
        <_>
          12 1 4 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 9 4 15 -1.</_>
        <_>
          17 14 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 12 10 -1.</_>
        <_>
          1 0 6 5 2.</_>
        <_>
          7 5 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 5 3 -1.</_>
        <_>
          5 15 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 3 3 19 -1.</_>
        <_>
          18 3 1 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 8 5 -1.</_>
        <_>
          19 1 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 20 24 4 -1.</_>
        <_>
          13 20 12 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 24 6 -1.</_>
        <_>
          9 14 8 2 9.</_></rects>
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
          15 3 10 21 -1.</_>
        <_>
          20 3 5 21 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 17 5 6 -1.</_>
        <_>
          11 19 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 21 15 -1.</_>
        <_>
          7 8 7 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 8 5 -1.</_>
        <_>
          7 11 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 12 4 -1.</_>
        <_>
          0 11 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 14 6 6 -1.</_>
        <_>
          20 16 2 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 8 6 -1.</_>
        <_>
          15 10 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 3 6 8 -1.</_>
        <_>
          19 3 3 4 2.</_>
        <_>
          22 7 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 15 15 -1.</_>
        <_>
          9 10 5 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 14 22 -1.</_>
        <_>
          1 3 7 11 2.</_>
        <_>
          8 14 7 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 4 4 15 -1.</_>
        <_>
          21 4 2 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 8 14 -1.</_>
        <_>
          12 3 4 7 2.</_>
        <_>
          16 10 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 18 6 -1.</_>
        <_>
          13 8 6 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 23 4 -1.</_>
        <_>
          0 21 23 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 22 18 2 -1.</_>
        <_>
          9 22 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 8 2 -1.</_>
        <_>
          13 11 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 15 21 -1.</_>
        <_>
          6 1 5 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 7 4 -1.</_>
        <_>
          16 8 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 21 12 3 -1.</_>
        <_>
          17 21 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 17 11 8 -1.</_>
        <_>
          3 21 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 6 16 -1.</_>
        <_>
          18 7 3 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 2 18 -1.</_>
        <_>
          1 3 1 9 2.</_>
        <_>
          2 12 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 9 19 -1.</_>
        <_>
          3 3 3 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 3 18 -1.</_>
        <_>
          15 16 3 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 19 21 6 -1.</_>
        <_>
          3 22 21 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 12 12 -1.</_>
        <_>
          5 16 12 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 20 14 5 -1.</_>
        <_>
          18 20 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 20 7 -1.</_>
        <_>
          10 18 10 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 3 4 14 -1.</_>
        <_>
          22 3 2 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 4 10 -1.</_>
        <_>
          5 15 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 12 17 -1.</_>
        <_>
          13 8 6 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 10 1 -1.</_>
        <_>
          7 0 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 18 3 -1.</_>
        <_>
          6 7 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 6 7 -1.</_>
        <_>
          3 5 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 18 23 -1.</_>
        <_>
          6 0 6 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 8 6 -1.</_>
        <_>
          9 18 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 18 12 -1.</_>
        <_>
          11 13 6 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 1 6 -1.</_>
        <_>
          14 9 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 2 4 15 -1.</_>
        <_>
          21 7 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 4 4 -1.</_>
        <_>
          8 10 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 8 15 -1.</_>
        <_>
          11 4 4 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 6 12 -1.</_>
        <_>
          1 2 3 6 2.</_>
        <_>
          4 8 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 10 9 -1.</_>
        <_>
          11 3 5 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 6 10 -1.</_>
        <_>
          0 0 3 5 2.</_>
        <_>
          3 5 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 11 12 -1.</_>
        <_>
          7 17 11 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 18 10 4 -1.</_>
        <_>
          11 20 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 16 12 -1.</_>
        <_>
          0 3 8 6 2.</_>
        <_>
          8 9 8 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 16 2 -1.</_>
        <_>
          13 1 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 18 22 -1.</_>
        <_>
          7 0 9 11 2.</_>
        <_>
          16 11 9 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 10 1 -1.</_>
        <_>
          8 3 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 9 3 -1.</_>
        <_>
          3 12 3 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 15 21 -1.</_>
        <_>
          10 0 5 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 12 4 -1.</_>
        <_>
          8 6 12 2 2.</_></rects>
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
          13 4 12 13 -1.</_>
        <_>
          17 4 4 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 12 25 -1.</_>
        <_>
          18 0 6 25 2.</_></rects>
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
          4 12 4 3 -1.</_>
        <_>
          4 13 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 4 21 -1.</_>
        <_>
          1 9 4 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 10 4 -1.</_>
        <_>
          2 15 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 16 4 -1.</_>
        <_>
          9 5 8 2 2.</_>
        <_>
          17 7 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 20 8 1 -1.</_>
        <_>
          15 20 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 24 8 1 -1.</_>
        <_>
          4 24 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 8 3 -1.</_>
        <_>
          4 8 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 14 22 -1.</_>
        <_>
          0 14 14 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 21 12 -1.</_>
        <_>
          8 14 7 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 17 12 6 -1.</_>
        <_>
          4 20 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 9 13 -1.</_>
        <_>
          8 3 3 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 4 4 -1.</_>
        <_>
          10 4 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 12 14 -1.</_>
        <_>
          4 1 4 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 22 12 2 -1.</_>
        <_>
          11 22 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 18 6 3 -1.</_>
        <_>
          14 19 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 8 7 -1.</_>
        <_>
          10 13 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 8 14 -1.</_>
        <_>
          10 10 4 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 18 4 -1.</_>
        <_>
          4 7 9 2 2.</_>
        <_>
          13 9 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 15 6 -1.</_>
        <_>
          0 7 15 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 5 7 6 -1.</_>
        <_>
          18 7 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 21 6 2 -1.</_>
        <_>
          3 21 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 7 15 -1.</_>
        <_>
          8 15 7 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 17 10 8 -1.</_>
        <_>
          0 21 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 12 16 -1.</_>
        <_>
          11 8 4 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 14 18 -1.</_>
        <_>
          10 10 14 9 2.</_></rects>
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
          18 8 3 16 -1.</_>
        <_>
          18 16 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 19 10 -1.</_>
        <_>
          6 19 19 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 23 18 2 -1.</_>
        <_>
          16 23 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 22 18 3 -1.</_>
        <_>
          9 22 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 5 10 -1.</_>
        <_>
          5 18 5 5 2.</_></rects>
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
          1 1 4 18 -1.</_>
        <_>
          1 1 2 9 2.</_>
        <_>
          3 10 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 18 6 -1.</_>
        <_>
          0 22 18 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 15 15 -1.</_>
        <_>
          6 15 15 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 0 5 12 -1.</_>
        <_>
          20 6 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 21 16 -1.</_>
        <_>
          3 11 21 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 3 2 21 -1.</_>
        <_>
          22 3 1 21 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 16 24 -1.</_>
        <_>
          5 8 16 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 12 11 -1.</_>
        <_>
          12 14 6 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 8 6 -1.</_>
        <_>
          4 5 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 12 14 -1.</_>
        <_>
          6 1 4 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 14 12 -1.</_>
        <_>
          5 17 14 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 20 10 -1.</_>
        <_>
          5 2 10 5 2.</_>
        <_>
          15 7 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 9 16 -1.</_>
        <_>
          14 8 3 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 5 15 -1.</_>
        <_>
          11 15 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 12 10 -1.</_>
        <_>
          13 2 6 5 2.</_>
        <_>
          19 7 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 15 18 -1.</_>
        <_>
          8 12 15 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 17 19 4 -1.</_>
        <_>
          2 19 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 14 16 -1.</_>
        <_>
          13 8 7 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 12 6 -1.</_>
        <_>
          14 6 4 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 8 3 -1.</_>
        <_>
          20 0 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 10 12 -1.</_>
        <_>
          0 2 5 6 2.</_>
        <_>
          5 8 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 18 8 -1.</_>
        <_>
          0 4 9 4 2.</_>
        <_>
          9 8 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 21 13 -1.</_>
        <_>
          10 0 7 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 9 15 -1.</_>
        <_>
          11 4 3 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 14 8 -1.</_>
        <_>
          11 7 7 4 2.</_>
        <_>
          18 11 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 21 21 -1.</_>
        <_>
          8 10 7 7 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 9 22 -1.</_>
        <_>
          3 3 3 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 22 16 2 -1.</_>
        <_>
          9 23 16 1 2.</_></rects>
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
          0 0 12 1 -1.</_>
        <_>
          6 0 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 22 20 1 -1.</_>
        <_>
          13 22 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 14 7 2 -1.</_>
        <_>
          18 15 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 24 3 -1.</_>
        <_>
          8 6 8 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 10 3 -1.</_>
        <_>
          8 6 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 12 3 -1.</_>
        <_>
          6 14 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 8 4 -1.</_>
        <_>
          5 16 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 17 10 8 -1.</_>
        <_>
          3 21 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 8 14 -1.</_>
        <_>
          15 6 4 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 17 3 -1.</_>
        <_>
          3 7 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 12 13 -1.</_>
        <_>
          9 5 4 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 5 4 -1.</_>
        <_>
          0 21 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 20 8 -1.</_>
        <_>
          3 10 10 4 2.</_>
        <_>
          13 14 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 13 8 2 -1.</_>
        <_>
          20 13 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 18 9 -1.</_>
        <_>
          10 14 6 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 23 22 -1.</_>
        <_>
          1 11 23 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 12 4 -1.</_>
        <_>
          8 11 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 10 8 -1.</_>
        <_>
          8 12 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 16 2 -1.</_>
        <_>
          9 16 16 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 12 2 -1.</_>
        <_>
          7 4 6 1 2.</_>
        <_>
          13 5 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 24 3 -1.</_>
        <_>
          8 19 8 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 8 22 -1.</_>
        <_>
          16 3 4 22 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 18 9 -1.</_>
        <_>
          7 8 6 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 4 8 6 -1.</_>
        <_>
          17 4 4 3 2.</_>
        <_>
          21 7 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 7 14 -1.</_>
        <_>
          7 16 7 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 14 14 -1.</_>
        <_>
          18 10 7 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 20 14 4 -1.</_>
        <_>
          7 20 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 14 21 -1.</_>
        <_>
          13 1 7 21 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 10 6 -1.</_>
        <_>
          0 7 5 3 2.</_>
        <_>
          5 10 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 15 12 -1.</_>
        <_>
          5 17 15 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 19 24 -1.</_>
        <_>
          3 8 19 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 14 22 -1.</_>
        <_>
          18 1 7 22 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 14 6 -1.</_>
        <_>
          6 20 14 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 11 12 -1.</_>
        <_>
          3 15 11 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 12 3 -1.</_>
        <_>
          19 0 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 18 9 -1.</_>
        <_>
          13 6 6 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 4 9 -1.</_>
        <_>
          11 10 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 11 4 -1.</_>
        <_>
          10 10 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 14 1 -1.</_>
        <_>
          9 1 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 14 10 -1.</_>
        <_>
          4 0 7 5 2.</_>
        <_>
          11 5 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 18 23 -1.</_>
        <_>
          6 1 6 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 8 10 6 -1.</_>
        <_>
          15 8 5 3 2.</_>
        <_>
          20 11 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 23 12 1 -1.</_>
        <_>
          18 23 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 8 3 -1.</_>
        <_>
          9 12 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 9 12 -1.</_>
        <_>
          9 5 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 13 3 8 -1.</_>
        <_>
          19 17 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 16 13 4 -1.</_>
        <_>
          3 18 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 12 7 -1.</_>
        <_>
          13 12 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 19 24 1 -1.</_>
        <_>
          9 19 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 21 20 4 -1.</_>
        <_>
          1 23 20 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 1 4 -1.</_>
        <_>
          12 8 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 12 18 -1.</_>
        <_>
          12 12 12 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 8 2 -1.</_>
        <_>
          8 13 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 6 24 -1.</_>
        <_>
          17 1 2 24 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 12 6 -1.</_>
        <_>
          13 0 6 3 2.</_>
        <_>
          19 3 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 6 8 6 -1.</_>
        <_>
          17 6 4 3 2.</_>
        <_>
          21 9 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 14 1 -1.</_>
        <_>
          16 0 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 21 16 4 -1.</_>
        <_>
          12 21 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 12 8 -1.</_>
        <_>
          13 19 12 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 5 20 -1.</_>
        <_>
          5 15 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 10 18 -1.</_>
        <_>
          9 7 5 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 10 11 -1.</_>
        <_>
          6 2 5 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 15 6 -1.</_>
        <_>
          14 10 5 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 12 12 -1.</_>
        <_>
          16 15 4 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 6 20 -1.</_>
        <_>
          15 0 2 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 17 5 6 -1.</_>
        <_>
          12 20 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 10 2 -1.</_>
        <_>
          0 9 5 1 2.</_>
        <_>
          5 10 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 18 15 -1.</_>
        <_>
          8 13 6 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 6 7 -1.</_>
        <_>
          8 11 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 23 20 -1.</_>
        <_>
          1 13 23 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 18 14 5 -1.</_>
        <_>
          15 18 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 10 12 -1.</_>
        <_>
          4 17 10 4 3.</_></rects>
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
          1 3 24 7 -1.</_>
        <_>
          9 3 8 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 6 17 -1.</_>
        <_>
          6 4 2 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 2 8 10 -1.</_>
        <_>
          21 2 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 12 24 -1.</_>
        <_>
          13 1 6 12 2.</_>
        <_>
          19 13 6 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 5 14 10 -1.</_>
        <_>
          11 5 7 5 2.</_>
        <_>
          18 10 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 12 12 -1.</_>
        <_>
          4 16 12 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 14 4 -1.</_>
        <_>
          1 2 7 2 2.</_>
        <_>
          8 4 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 9 21 -1.</_>
        <_>
          6 4 3 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 13 4 -1.</_>
        <_>
          0 2 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 20 15 -1.</_>
        <_>
          2 15 20 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 3 18 -1.</_>
        <_>
          14 16 3 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 8 14 -1.</_>
        <_>
          4 3 4 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 18 18 4 -1.</_>
        <_>
          15 18 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 18 7 -1.</_>
        <_>
          9 18 9 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 12 15 -1.</_>
        <_>
          4 0 4 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 12 10 -1.</_>
        <_>
          13 12 6 5 2.</_>
        <_>
          19 17 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 17 24 -1.</_>
        <_>
          2 8 17 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 9 15 -1.</_>
        <_>
          4 15 9 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 18 9 6 -1.</_>
        <_>
          4 21 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 4 5 12 -1.</_>
        <_>
          19 8 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 6 8 4 -1.</_>
        <_>
          15 8 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 24 9 -1.</_>
        <_>
          8 12 8 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 22 16 2 -1.</_>
        <_>
          16 22 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 11 8 -1.</_>
        <_>
          2 18 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 23 24 1 -1.</_>
        <_>
          12 23 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 6 10 6 -1.</_>
        <_>
          15 8 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 9 3 -1.</_>
        <_>
          5 12 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 12 4 -1.</_>
        <_>
          10 12 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 2 12 -1.</_>
        <_>
          12 18 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 16 18 -1.</_>
        <_>
          0 7 8 9 2.</_>
        <_>
          8 16 8 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 8 16 -1.</_>
        <_>
          9 0 4 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 3 9 6 -1.</_>
        <_>
          16 5 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 9 17 -1.</_>
        <_>
          11 3 3 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 18 4 -1.</_>
        <_>
          3 3 9 2 2.</_>
        <_>
          12 5 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 12 17 -1.</_>
        <_>
          11 8 4 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 21 14 4 -1.</_>
        <_>
          10 23 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 17 12 -1.</_>
        <_>
          3 17 17 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 18 15 -1.</_>
        <_>
          7 8 6 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 23 16 -1.</_>
        <_>
          1 8 23 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 15 4 -1.</_>
        <_>
          9 10 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 8 6 -1.</_>
        <_>
          8 20 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 18 9 -1.</_>
        <_>
          1 15 18 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 6 23 -1.</_>
        <_>
          17 1 2 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 21 21 -1.</_>
        <_>
          9 11 7 7 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 5 9 -1.</_>
        <_>
          13 13 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 20 15 5 -1.</_>
        <_>
          5 20 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 14 2 -1.</_>
        <_>
          8 7 14 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 12 3 -1.</_>
        <_>
          4 6 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 10 2 -1.</_>
        <_>
          9 0 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 16 15 -1.</_>
        <_>
          16 3 8 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 16 22 -1.</_>
        <_>
          9 3 8 11 2.</_>
        <_>
          17 14 8 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 21 15 3 -1.</_>
        <_>
          14 21 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 20 24 1 -1.</_>
        <_>
          9 20 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 9 8 -1.</_>
        <_>
          9 15 3 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 18 14 -1.</_>
        <_>
          6 5 9 7 2.</_>
        <_>
          15 12 9 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 6 22 -1.</_>
        <_>
          13 1 3 11 2.</_>
        <_>
          16 12 3 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 13 3 -1.</_>
        <_>
          10 4 13 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 13 6 9 -1.</_>
        <_>
          17 13 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 10 9 -1.</_>
        <_>
          10 10 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 12 15 -1.</_>
        <_>
          11 15 12 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 20 14 2 -1.</_>
        <_>
          0 21 14 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 8 7 4 -1.</_>
        <_>
          17 10 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 15 7 -1.</_>
        <_>
          5 1 5 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 16 4 -1.</_>
        <_>
          0 1 8 2 2.</_>
        <_>
          8 3 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 6 1 -1.</_>
        <_>
          3 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 14 4 -1.</_>
        <_>
          2 5 7 2 2.</_>
        <_>
          9 7 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 17 20 -1.</_>
        <_>
          8 15 17 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 4 22 -1.</_>
        <_>
          0 3 2 11 2.</_>
        <_>
          2 14 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 15 8 -1.</_>
        <_>
          10 11 5 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 6 16 -1.</_>
        <_>
          7 16 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 22 16 3 -1.</_>
        <_>
          17 22 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 6 8 -1.</_>
        <_>
          3 7 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 12 19 -1.</_>
        <_>
          15 3 6 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 11 15 -1.</_>
        <_>
          5 15 11 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 11 12 -1.</_>
        <_>
          3 16 11 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 19 11 6 -1.</_>
        <_>
          7 22 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 24 22 1 -1.</_>
        <_>
          11 24 11 1 2.</_></rects>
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
          1 0 9 25 -1.</_>
        <_>
          4 0 3 25 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 8 4 -1.</_>
        <_>
          1 7 4 2 2.</_>
        <_>
          5 9 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 7 6 15 -1.</_>
        <_>
          17 12 6 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 8 6 -1.</_>
        <_>
          6 18 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 1 12 -1.</_>
        <_>
          3 6 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 11 12 -1.</_>
        <_>
          3 19 11 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 6 20 -1.</_>
        <_>
          8 0 3 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 7 3 -1.</_>
        <_>
          3 12 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 9 22 -1.</_>
        <_>
          16 3 3 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 6 4 -1.</_>
        <_>
          10 8 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 14 2 -1.</_>
        <_>
          8 0 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 13 7 12 -1.</_>
        <_>
          12 17 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 12 12 -1.</_>
        <_>
          16 8 4 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 17 11 6 -1.</_>
        <_>
          3 20 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 12 15 -1.</_>
        <_>
          0 14 12 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 8 20 -1.</_>
        <_>
          0 4 4 10 2.</_>
        <_>
          4 14 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 14 4 6 -1.</_>
        <_>
          22 14 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 14 11 -1.</_>
        <_>
          12 14 7 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 10 6 -1.</_>
        <_>
          0 6 5 3 2.</_>
        <_>
          5 9 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 15 12 9 -1.</_>
        <_>
          14 15 4 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 9 2 -1.</_>
        <_>
          11 7 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 10 7 -1.</_>
        <_>
          20 0 5 7 2.</_></rects>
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
          15 4 10 16 -1.</_>
        <_>
          15 4 5 8 2.</_>
        <_>
          20 12 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 7 6 11 -1.</_>
        <_>
          15 7 2 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 23 16 2 -1.</_>
        <_>
          5 23 8 1 2.</_>
        <_>
          13 24 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 24 15 -1.</_>
        <_>
          8 14 8 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 15 6 -1.</_>
        <_>
          11 14 5 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 10 14 -1.</_>
        <_>
          8 11 5 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 20 15 5 -1.</_>
        <_>
          12 20 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 16 2 -1.</_>
        <_>
          5 7 8 1 2.</_>
        <_>
          13 8 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 6 6 -1.</_>
        <_>
          20 0 3 6 2.</_></rects>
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
          7 22 9 2 -1.</_>
        <_>
          10 22 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 20 4 -1.</_>
        <_>
          2 1 10 2 2.</_>
        <_>
          12 3 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 6 6 19 -1.</_>
        <_>
          15 6 2 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 4 20 -1.</_>
        <_>
          16 15 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 4 22 -1.</_>
        <_>
          0 1 2 11 2.</_>
        <_>
          2 12 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 6 10 -1.</_>
        <_>
          7 0 2 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 22 1 -1.</_>
        <_>
          13 1 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 6 6 8 -1.</_>
        <_>
          22 6 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 17 6 -1.</_>
        <_>
          5 3 17 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 24 9 -1.</_>
        <_>
          9 6 8 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 5 9 -1.</_>
        <_>
          15 10 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 8 2 -1.</_>
        <_>
          13 13 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 8 8 5 -1.</_>
        <_>
          19 8 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 18 18 -1.</_>
        <_>
          7 4 9 9 2.</_>
        <_>
          16 13 9 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 22 1 -1.</_>
        <_>
          12 1 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 2 15 -1.</_>
        <_>
          4 0 1 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 8 4 16 -1.</_>
        <_>
          16 16 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 8 10 -1.</_>
        <_>
          7 20 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 21 16 4 -1.</_>
        <_>
          8 21 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 12 12 -1.</_>
        <_>
          8 16 12 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 24 24 -1.</_>
        <_>
          1 9 24 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 19 8 6 -1.</_>
        <_>
          12 22 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 14 14 -1.</_>
        <_>
          12 5 7 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 9 3 -1.</_>
        <_>
          6 8 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 4 3 -1.</_>
        <_>
          8 8 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 22 16 -1.</_>
        <_>
          11 1 11 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 12 3 -1.</_>
        <_>
          9 13 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 4 2 -1.</_>
        <_>
          11 13 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 16 9 -1.</_>
        <_>
          16 0 8 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 6 7 6 -1.</_>
        <_>
          17 9 7 3 2.</_></rects>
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
          2 9 17 12 -1.</_>
        <_>
          2 13 17 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 4 7 -1.</_>
        <_>
          2 10 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 10 12 -1.</_>
        <_>
          7 8 10 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 15 12 -1.</_>
        <_>
          7 17 15 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 9 10 -1.</_>
        <_>
          10 8 3 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 5 18 -1.</_>
        <_>
          0 15 5 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 12 25 -1.</_>
        <_>
          7 0 4 25 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 18 15 -1.</_>
        <_>
          7 14 6 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 19 2 -1.</_>
        <_>
          6 4 19 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 15 12 -1.</_>
        <_>
          7 13 5 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 13 6 -1.</_>
        <_>
          1 18 13 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 9 22 -1.</_>
        <_>
          13 0 3 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 22 8 2 -1.</_>
        <_>
          20 22 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 21 24 4 -1.</_>
        <_>
          12 21 12 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 16 2 -1.</_>
        <_>
          5 8 8 1 2.</_>
        <_>
          13 9 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 6 11 -1.</_>
        <_>
          4 6 2 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 24 21 -1.</_>
        <_>
          8 8 8 7 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 12 3 -1.</_>
        <_>
          1 4 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 2 16 -1.</_>
        <_>
          12 17 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 8 11 -1.</_>
        <_>
          16 9 4 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 18 20 6 -1.</_>
        <_>
          2 21 20 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 15 15 -1.</_>
        <_>
          6 15 5 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 23 4 -1.</_>
        <_>
          0 2 23 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 16 10 -1.</_>
        <_>
          8 9 8 5 2.</_>
        <_>
          16 14 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 16 8 -1.</_>
        <_>
          9 3 8 4 2.</_>
        <_>
          17 7 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 12 6 -1.</_>
        <_>
          11 8 4 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 12 14 -1.</_>
        <_>
          5 0 6 7 2.</_>
        <_>
          11 7 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 8 3 -1.</_>
        <_>
          10 15 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 0 1 4 -1.</_>
        <_>
          19 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 7 3 9 -1.</_>
        <_>
          18 10 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 12 12 -1.</_>
        <_>
          0 1 6 6 2.</_>
        <_>
          6 7 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 10 4 -1.</_>
        <_>
          7 0 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 9 13 -1.</_>
        <_>
          10 11 3 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 17 4 8 -1.</_>
        <_>
          23 17 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 8 1 -1.</_>
        <_>
          4 14 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 18 6 -1.</_>
        <_>
          2 0 9 3 2.</_>
        <_>
          11 3 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 4 8 1 -1.</_>
        <_>
          19 4 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 12 3 -1.</_>
        <_>
          17 6 4 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 6 15 -1.</_>
        <_>
          16 4 2 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 5 2 -1.</_>
        <_>
          12 7 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 18 4 4 -1.</_>
        <_>
          3 18 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 16 12 9 -1.</_>
        <_>
          10 19 12 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 7 2 -1.</_>
        <_>
          1 10 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 14 20 -1.</_>
        <_>
          3 11 14 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 6 14 -1.</_>
        <_>
          10 16 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 7 6 7 -1.</_>
        <_>
          22 7 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 19 9 6 -1.</_>
        <_>
          9 22 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 6 12 -1.</_>
        <_>
          9 17 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 3 8 -1.</_>
        <_>
          3 14 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 22 14 3 -1.</_>
        <_>
          7 22 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 6 4 -1.</_>
        <_>
          4 9 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 12 9 -1.</_>
        <_>
          16 14 4 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 9 12 3 -1.</_>
        <_>
          17 10 4 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 11 4 9 -1.</_>
        <_>
          16 14 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 9 24 -1.</_>
        <_>
          19 1 3 24 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 15 12 -1.</_>
        <_>
          3 14 15 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 17 13 4 -1.</_>
        <_>
          9 19 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 12 19 -1.</_>
        <_>
          4 0 4 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 9 3 3 -1.</_>
        <_>
          19 10 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 12 18 -1.</_>
        <_>
          15 3 4 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 12 13 -1.</_>
        <_>
          10 8 4 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 12 16 -1.</_>
        <_>
          0 8 6 8 2.</_>
        <_>
          6 16 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 20 4 -1.</_>
        <_>
          5 6 10 2 2.</_>
        <_>
          15 8 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 20 6 -1.</_>
        <_>
          10 19 10 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 8 12 -1.</_>
        <_>
          15 10 4 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 24 18 -1.</_>
        <_>
          9 13 8 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 15 15 -1.</_>
        <_>
          8 12 5 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 2 8 16 -1.</_>
        <_>
          17 2 4 8 2.</_>
        <_>
          21 10 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 16 10 -1.</_>
        <_>
          8 5 16 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 16 6 -1.</_>
        <_>
          5 7 16 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 6 4 -1.</_>
        <_>
          17 0 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 4 3 -1.</_>
        <_>
          8 14 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 18 14 -1.</_>
        <_>
          0 2 9 7 2.</_>
        <_>
          9 9 9 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 10 3 -1.</_>
        <_>
          10 12 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 10 4 -1.</_>
        <_>
          1 16 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 12 18 -1.</_>
        <_>
          0 5 6 9 2.</_>
        <_>
          6 14 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 6 22 -1.</_>
        <_>
          17 0 2 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 24 20 1 -1.</_>
        <_>
          11 24 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 13 6 2 -1.</_>
        <_>
          4 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 10 12 -1.</_>
        <_>
          7 18 10 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 9 18 -1.</_>
        <_>
          6 7 3 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 8 2 -1.</_>
        <_>
          2 12 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 4 12 -1.</_>
        <_>
          0 8 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 11 21 -1.</_>
        <_>
          10 11 11 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 14 2 -1.</_>
        <_>
          5 11 14 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 6 11 -1.</_>
        <_>
          6 4 2 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 21 2 -1.</_>
        <_>
          0 15 21 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 18 3 -1.</_>
        <_>
          6 10 6 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 2 2 22 -1.</_>
        <_>
          22 2 1 22 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 17 6 -1.</_>
        <_>
          4 13 17 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 6 13 -1.</_>
        <_>
          10 3 2 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 18 14 7 -1.</_>
        <_>
          12 18 7 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 13 20 2 -1.</_>
        <_>
          1 13 10 1 2.</_>
        <_>
          11 14 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 20 12 1 -1.</_>
        <_>
          12 20 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 9 8 -1.</_>
        <_>
          6 21 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 18 10 4 -1.</_>
        <_>
          3 20 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 12 6 -1.</_>
        <_>
          11 13 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 15 15 -1.</_>
        <_>
          1 15 15 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 17 3 8 -1.</_>
        <_>
          0 21 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 4 12 -1.</_>
        <_>
          5 9 2 6 2.</_>
        <_>
          7 15 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 6 2 -1.</_>
        <_>
          9 7 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 4 6 -1.</_>
        <_>
          4 4 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 2 14 -1.</_>
        <_>
          7 16 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 12 12 -1.</_>
        <_>
          6 19 12 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 12 2 -1.</_>
        <_>
          17 0 6 2 2.</_></rects>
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
          15 12 4 10 -1.</_>
        <_>
          15 17 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 10 2 -1.</_>
        <_>
          12 12 10 1 2.</_></rects>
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
          7 6 10 13 -1.</_>
        <_>
          12 6 5 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 10 2 -1.</_>
        <_>
          5 9 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 12 15 -1.</_>
        <_>
          13 7 6 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 13 2 -1.</_>
        <_>
          4 9 13 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 9 15 -1.</_>
        <_>
          3 9 3 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 6 11 -1.</_>
        <_>
          3 6 3 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 12 23 -1.</_>
        <_>
          18 0 6 23 2.</_></rects>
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
          9 15 12 9 -1.</_>
        <_>
          9 18 12 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 20 14 1 -1.</_>
        <_>
          17 20 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 8 14 -1.</_>
        <_>
          17 0 4 7 2.</_>
        <_>
          21 7 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 24 15 -1.</_>
        <_>
          8 8 8 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 12 13 -1.</_>
        <_>
          11 7 4 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 10 2 10 -1.</_>
        <_>
          20 15 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 15 2 -1.</_>
        <_>
          7 11 15 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 19 10 6 -1.</_>
        <_>
          6 19 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 6 15 -1.</_>
        <_>
          16 15 6 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 23 4 -1.</_>
        <_>
          0 20 23 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 3 15 -1.</_>
        <_>
          0 7 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 15 18 -1.</_>
        <_>
          6 2 5 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 18 4 -1.</_>
        <_>
          1 8 9 2 2.</_>
        <_>
          10 10 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 4 2 4 -1.</_>
        <_>
          15 6 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 4 15 -1.</_>
        <_>
          1 14 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 9 20 -1.</_>
        <_>
          11 4 3 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 10 12 -1.</_>
        <_>
          0 1 5 6 2.</_>
        <_>
          5 7 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 22 20 -1.</_>
        <_>
          1 10 22 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 15 5 2 -1.</_>
        <_>
          14 16 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 11 4 -1.</_>
        <_>
          3 5 11 2 2.</_></rects>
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
          7 15 9 6 -1.</_>
        <_>
          7 18 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 1 3 21 -1.</_>
        <_>
          20 1 1 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 18 12 6 -1.</_>
        <_>
          18 18 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 21 9 -1.</_>
        <_>
          9 14 7 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 7 5 8 -1.</_>
        <_>
          19 11 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 12 6 -1.</_>
        <_>
          0 14 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 7 3 -1.</_>
        <_>
          3 14 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 20 1 -1.</_>
        <_>
          13 1 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 22 4 -1.</_>
        <_>
          1 5 11 2 2.</_>
        <_>
          12 7 11 2 2.</_></rects>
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
          13 13 8 12 -1.</_>
        <_>
          13 17 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 15 9 -1.</_>
        <_>
          5 11 15 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 10 4 -1.</_>
        <_>
          6 1 5 2 2.</_>
        <_>
          11 3 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 9 18 -1.</_>
        <_>
          8 7 3 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 18 21 -1.</_>
        <_>
          9 3 9 21 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 6 5 -1.</_>
        <_>
          3 14 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 6 11 -1.</_>
        <_>
          9 1 3 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 9 5 3 -1.</_>
        <_>
          15 10 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 11 6 -1.</_>
        <_>
          11 8 11 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 19 15 6 -1.</_>
        <_>
          7 19 5 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 6 5 4 -1.</_>
        <_>
          15 8 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 2 2 12 -1.</_>
        <_>
          23 8 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 10 10 -1.</_>
        <_>
          12 6 5 5 2.</_>
        <_>
          17 11 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 6 18 -1.</_>
        <_>
          11 16 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 7 12 12 -1.</_>
        <_>
          19 7 6 12 2.</_></rects>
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
          10 12 7 10 -1.</_>
        <_>
          10 17 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 16 24 -1.</_>
        <_>
          4 8 16 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 6 2 -1.</_>
        <_>
          6 12 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 9 2 -1.</_>
        <_>
          6 12 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 8 8 -1.</_>
        <_>
          0 4 4 4 2.</_>
        <_>
          4 8 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 14 16 -1.</_>
        <_>
          13 9 7 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 21 6 4 -1.</_>
        <_>
          3 21 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 9 3 8 -1.</_>
        <_>
          20 13 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 14 15 -1.</_>
        <_>
          9 14 14 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 15 20 8 -1.</_>
        <_>
          2 19 20 4 2.</_></rects>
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
          1 14 4 10 -1.</_>
        <_>
          1 19 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 6 12 -1.</_>
        <_>
          2 7 2 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 12 8 3 -1.</_>
        <_>
          17 13 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 14 10 10 -1.</_>
        <_>
          16 14 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 12 9 -1.</_>
        <_>
          11 11 4 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 15 7 2 -1.</_>
        <_>
          12 16 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 12 21 -1.</_>
        <_>
          5 0 4 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 19 5 6 -1.</_>
        <_>
          16 22 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 13 2 -1.</_>
        <_>
          10 14 13 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 23 12 1 -1.</_>
        <_>
          12 23 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 15 12 -1.</_>
        <_>
          12 12 5 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 2 10 6 -1.</_>
        <_>
          15 2 5 3 2.</_>
        <_>
          20 5 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 12 14 -1.</_>
        <_>
          12 4 4 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 12 10 -1.</_>
        <_>
          11 8 4 10 3.</_></rects>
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
          13 21 12 2 -1.</_>
        <_>
          19 21 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 14 12 -1.</_>
        <_>
          5 8 14 4 3.</_></rects>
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
          4 13 16 12 -1.</_>
        <_>
          4 17 16 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 17 14 6 -1.</_>
        <_>
          3 20 14 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 15 6 10 -1.</_>
        <_>
          16 20 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 7 4 -1.</_>
        <_>
          10 10 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 14 2 -1.</_>
        <_>
          8 2 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 16 6 -1.</_>
        <_>
          9 5 8 3 2.</_>
        <_>
          17 8 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 14 3 -1.</_>
        <_>
          13 2 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 6 16 -1.</_>
        <_>
          18 0 3 8 2.</_>
        <_>
          21 8 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 2 6 17 -1.</_>
        <_>
          17 2 2 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 24 8 -1.</_>
        <_>
          12 15 12 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 18 20 -1.</_>
        <_>
          7 2 9 10 2.</_>
        <_>
          16 12 9 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 15 4 -1.</_>
        <_>
          10 13 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 2 3 -1.</_>
        <_>
          6 13 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 6 4 -1.</_>
        <_>
          12 6 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 16 4 -1.</_>
        <_>
          3 2 16 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 4 3 -1.</_>
        <_>
          13 11 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 6 14 -1.</_>
        <_>
          8 4 3 7 2.</_>
        <_>
          11 11 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 11 4 2 -1.</_>
        <_>
          15 12 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 6 8 -1.</_>
        <_>
          16 5 3 8 2.</_></rects>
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
          14 21 6 3 -1.</_>
        <_>
          16 21 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 14 2 -1.</_>
        <_>
          8 17 7 1 2.</_>
        <_>
          15 18 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 23 14 -1.</_>
        <_>
          2 14 23 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 13 2 -1.</_>
        <_>
          5 10 13 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 8 5 -1.</_>
        <_>
          4 11 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 9 3 14 -1.</_>
        <_>
          17 16 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 13 14 -1.</_>
        <_>
          5 18 13 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 19 6 5 -1.</_>
        <_>
          22 19 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 1 10 -1.</_>
        <_>
          4 15 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 4 4 -1.</_>
        <_>
          12 8 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 7 12 -1.</_>
        <_>
          3 15 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 6 3 9 -1.</_>
        <_>
          13 9 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 14 10 -1.</_>
        <_>
          15 13 7 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 16 4 -1.</_>
        <_>
          8 18 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 9 2 3 -1.</_>
        <_>
          13 10 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 4 10 -1.</_>
        <_>
          10 19 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 16 11 8 -1.</_>
        <_>
          6 20 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 18 18 -1.</_>
        <_>
          7 1 6 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 4 3 -1.</_>
        <_>
          11 10 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 0 6 15 -1.</_>
        <_>
          21 5 2 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 18 15 -1.</_>
        <_>
          1 15 18 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 6 4 16 -1.</_>
        <_>
          23 6 2 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 24 12 -1.</_>
        <_>
          8 9 8 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 13 6 3 -1.</_>
        <_>
          16 14 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 8 1 -1.</_>
        <_>
          4 0 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 18 10 -1.</_>
        <_>
          0 0 9 5 2.</_>
        <_>
          9 5 9 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 12 16 -1.</_>
        <_>
          11 1 6 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 14 9 3 -1.</_>
        <_>
          15 15 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 7 12 -1.</_>
        <_>
          0 15 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 10 17 -1.</_>
        <_>
          13 2 5 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 24 22 1 -1.</_>
        <_>
          14 24 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 13 4 -1.</_>
        <_>
          0 5 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 9 24 -1.</_>
        <_>
          4 1 3 24 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 10 25 -1.</_>
        <_>
          19 0 5 25 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 16 2 -1.</_>
        <_>
          7 16 16 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 8 3 4 -1.</_>
        <_>
          18 10 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 7 6 12 -1.</_>
        <_>
          21 11 2 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 8 10 -1.</_>
        <_>
          2 0 4 5 2.</_>
        <_>
          6 5 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 9 12 -1.</_>
        <_>
          6 10 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 16 9 9 -1.</_>
        <_>
          7 19 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 21 7 4 -1.</_>
        <_>
          4 23 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 21 9 -1.</_>
        <_>
          8 14 7 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 20 8 5 -1.</_>
        <_>
          18 20 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 22 22 2 -1.</_>
        <_>
          13 22 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 12 4 -1.</_>
        <_>
          0 14 6 2 2.</_>
        <_>
          6 16 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 14 20 -1.</_>
        <_>
          5 11 14 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 4 3 -1.</_>
        <_>
          14 13 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 13 6 -1.</_>
        <_>
          8 20 13 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 18 11 6 -1.</_>
        <_>
          14 21 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 9 21 -1.</_>
        <_>
          11 3 3 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 8 4 -1.</_>
        <_>
          9 1 4 2 2.</_>
        <_>
          13 3 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 6 1 -1.</_>
        <_>
          16 1 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 9 9 -1.</_>
        <_>
          8 11 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 22 22 -1.</_>
        <_>
          0 11 22 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 13 4 12 -1.</_>
        <_>
          19 13 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 21 15 -1.</_>
        <_>
          2 15 21 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 22 16 -1.</_>
        <_>
          0 3 11 8 2.</_>
        <_>
          11 11 11 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 1 3 19 -1.</_>
        <_>
          21 1 1 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 4 14 -1.</_>
        <_>
          2 8 2 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 17 16 8 -1.</_>
        <_>
          10 17 8 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 12 16 -1.</_>
        <_>
          0 0 6 8 2.</_>
        <_>
          6 8 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 12 13 -1.</_>
        <_>
          7 12 4 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 24 7 -1.</_>
        <_>
          8 0 8 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 7 14 -1.</_>
        <_>
          6 16 7 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 3 6 -1.</_>
        <_>
          9 9 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 15 12 -1.</_>
        <_>
          4 16 15 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 8 9 -1.</_>
        <_>
          4 11 8 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 12 4 4 -1.</_>
        <_>
          23 12 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 12 3 10 -1.</_>
        <_>
          19 17 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 15 14 -1.</_>
        <_>
          8 11 5 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 5 2 -1.</_>
        <_>
          6 14 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 10 7 -1.</_>
        <_>
          14 12 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 19 16 6 -1.</_>
        <_>
          5 22 16 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 4 15 -1.</_>
        <_>
          6 15 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 10 9 -1.</_>
        <_>
          14 9 5 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 6 3 -1.</_>
        <_>
          7 8 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 3 12 -1.</_>
        <_>
          1 6 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 16 12 -1.</_>
        <_>
          3 17 16 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 18 23 -1.</_>
        <_>
          9 0 6 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 19 14 5 -1.</_>
        <_>
          18 19 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 16 4 -1.</_>
        <_>
          0 9 16 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 7 10 -1.</_>
        <_>
          14 9 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 15 17 10 -1.</_>
        <_>
          3 20 17 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 17 18 6 -1.</_>
        <_>
          4 20 18 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 8 3 -1.</_>
        <_>
          5 13 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 15 9 -1.</_>
        <_>
          5 0 5 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 10 8 -1.</_>
        <_>
          5 0 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 22 8 1 -1.</_>
        <_>
          18 22 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 12 2 -1.</_>
        <_>
          11 11 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 24 12 1 -1.</_>
        <_>
          18 24 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 9 9 -1.</_>
        <_>
          1 17 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 15 22 -1.</_>
        <_>
          9 12 15 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 12 15 -1.</_>
        <_>
          8 14 4 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 15 7 6 -1.</_>
        <_>
          8 18 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 16 8 -1.</_>
        <_>
          2 4 16 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 12 12 -1.</_>
        <_>
          4 9 4 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 3 4 -1.</_>
        <_>
          4 5 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 6 5 -1.</_>
        <_>
          10 10 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 12 10 -1.</_>
        <_>
          13 3 6 5 2.</_>
        <_>
          19 8 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 9 17 -1.</_>
        <_>
          15 6 3 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 8 2 -1.</_>
        <_>
          3 12 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 4 16 -1.</_>
        <_>
          8 3 2 8 2.</_>
        <_>
          10 11 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 14 2 -1.</_>
        <_>
          3 7 7 1 2.</_>
        <_>
          10 8 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 6 18 -1.</_>
        <_>
          16 3 2 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 1 22 -1.</_>
        <_>
          0 11 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 23 4 2 -1.</_>
        <_>
          5 23 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 10 2 -1.</_>
        <_>
          4 6 5 1 2.</_>
        <_>
          9 7 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 10 18 -1.</_>
        <_>
          0 6 5 9 2.</_>
        <_>
          5 15 5 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 15 20 -1.</_>
        <_>
          2 11 15 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 21 6 -1.</_>
        <_>
          9 3 7 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 15 9 -1.</_>
        <_>
          7 10 5 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 9 15 -1.</_>
        <_>
          3 15 3 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 16 5 6 -1.</_>
        <_>
          5 19 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 22 2 -1.</_>
        <_>
          13 0 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 20 24 -1.</_>
        <_>
          5 0 10 12 2.</_>
        <_>
          15 12 10 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 24 8 -1.</_>
        <_>
          13 15 12 8 2.</_></rects>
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
          12 2 12 2 -1.</_>
        <_>
          18 2 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 17 18 8 -1.</_>
        <_>
          1 21 18 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 7 9 -1.</_>
        <_>
          10 17 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 24 24 -1.</_>
        <_>
          0 8 24 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 18 15 6 -1.</_>
        <_>
          8 21 15 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 13 12 -1.</_>
        <_>
          3 16 13 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 21 18 -1.</_>
        <_>
          2 13 21 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 22 8 2 -1.</_>
        <_>
          21 22 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 8 12 12 -1.</_>
        <_>
          17 12 4 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 1 3 15 -1.</_>
        <_>
          23 6 1 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 23 17 2 -1.</_>
        <_>
          1 24 17 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 8 4 2 -1.</_>
        <_>
          13 9 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 5 3 -1.</_>
        <_>
          9 14 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 22 12 3 -1.</_>
        <_>
          7 22 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 14 7 3 -1.</_>
        <_>
          11 15 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 7 4 -1.</_>
        <_>
          10 16 7 2 2.</_></rects>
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
          0 6 7 16 -1.</_>
        <_>
          0 14 7 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 10 3 -1.</_>
        <_>
          14 9 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 18 15 -1.</_>
        <_>
          6 8 6 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 8 16 -1.</_>
        <_>
          0 6 4 8 2.</_>
        <_>
          4 14 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 9 16 -1.</_>
        <_>
          8 2 3 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 9 9 -1.</_>
        <_>
          10 9 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 8 3 -1.</_>
        <_>
          5 6 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 24 12 -1.</_>
        <_>
          9 11 8 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 2 12 -1.</_>
        <_>
          2 5 1 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 3 3 22 -1.</_>
        <_>
          19 3 1 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 24 18 -1.</_>
        <_>
          8 11 8 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 9 3 -1.</_>
        <_>
          7 12 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 17 18 7 -1.</_>
        <_>
          8 17 6 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 7 15 -1.</_>
        <_>
          13 15 7 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 6 18 -1.</_>
        <_>
          2 6 2 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 17 3 -1.</_>
        <_>
          6 4 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 2 13 -1.</_>
        <_>
          2 12 1 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 19 14 3 -1.</_>
        <_>
          18 19 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 2 12 -1.</_>
        <_>
          3 3 1 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 15 3 -1.</_>
        <_>
          6 7 5 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 6 21 -1.</_>
        <_>
          4 3 2 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 18 9 -1.</_>
        <_>
          7 10 18 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 6 4 6 -1.</_>
        <_>
          18 9 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 24 1 -1.</_>
        <_>
          13 0 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 4 8 -1.</_>
        <_>
          13 19 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 7 15 -1.</_>
        <_>
          7 14 7 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 6 12 -1.</_>
        <_>
          6 16 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 9 12 -1.</_>
        <_>
          12 11 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 5 10 13 -1.</_>
        <_>
          16 5 5 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 4 3 -1.</_>
        <_>
          7 5 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 1 18 -1.</_>
        <_>
          0 12 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 17 12 8 -1.</_>
        <_>
          14 17 4 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 12 18 -1.</_>
        <_>
          13 4 6 9 2.</_>
        <_>
          19 13 6 9 2.</_></rects>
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
          18 4 6 15 -1.</_>
        <_>
          20 4 2 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 9 2 -1.</_>
        <_>
          6 18 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 10 8 -1.</_>
        <_>
          15 7 5 4 2.</_>
        <_>
          20 11 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 4 14 -1.</_>
        <_>
          16 3 2 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 8 18 -1.</_>
        <_>
          0 2 4 9 2.</_>
        <_>
          4 11 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 22 4 3 -1.</_>
        <_>
          2 22 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 22 16 1 -1.</_>
        <_>
          14 22 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 3 22 -1.</_>
        <_>
          4 3 1 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 6 12 -1.</_>
        <_>
          0 5 3 6 2.</_>
        <_>
          3 11 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 7 16 -1.</_>
        <_>
          3 16 7 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 14 10 -1.</_>
        <_>
          6 17 14 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 20 12 5 -1.</_>
        <_>
          6 20 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 13 2 8 -1.</_>
        <_>
          21 17 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 3 6 -1.</_>
        <_>
          8 9 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 10 12 -1.</_>
        <_>
          8 10 5 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 10 2 -1.</_>
        <_>
          0 10 5 1 2.</_>
        <_>
          5 11 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 18 2 -1.</_>
        <_>
          14 0 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 24 6 -1.</_>
        <_>
          8 10 8 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 7 6 14 -1.</_>
        <_>
          19 7 3 7 2.</_>
        <_>
          22 14 3 7 2.</_></rects>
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
          14 1 9 24 -1.</_>
        <_>
          17 1 3 24 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 6 4 -1.</_>
        <_>
          3 10 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 4 12 -1.</_>
        <_>
          10 14 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 17 17 4 -1.</_>
        <_>
          7 19 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 18 15 6 -1.</_>
        <_>
          10 18 5 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 0 3 24 -1.</_>
        <_>
          23 8 1 8 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 17 6 -1.</_>
        <_>
          3 16 17 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 12 21 -1.</_>
        <_>
          12 4 4 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 15 21 -1.</_>
        <_>
          4 8 15 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 10 4 -1.</_>
        <_>
          1 4 5 2 2.</_>
        <_>
          6 6 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 1 3 19 -1.</_>
        <_>
          22 1 1 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 6 12 -1.</_>
        <_>
          3 3 2 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 5 3 -1.</_>
        <_>
          11 12 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 4 2 -1.</_>
        <_>
          13 13 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 18 22 -1.</_>
        <_>
          11 0 6 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 10 6 -1.</_>
        <_>
          14 4 5 3 2.</_>
        <_>
          19 7 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 21 4 3 -1.</_>
        <_>
          23 21 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 8 1 -1.</_>
        <_>
          5 0 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 18 16 -1.</_>
        <_>
          0 3 9 8 2.</_>
        <_>
          9 11 9 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 18 -1.</_>
        <_>
          0 0 10 9 2.</_>
        <_>
          10 9 10 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 5 7 4 -1.</_>
        <_>
          18 7 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 22 18 1 -1.</_>
        <_>
          15 22 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 3 24 -1.</_>
        <_>
          6 1 1 24 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 9 3 3 -1.</_>
        <_>
          20 10 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 14 7 9 -1.</_>
        <_>
          18 17 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 24 18 1 -1.</_>
        <_>
          10 24 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 11 2 6 -1.</_>
        <_>
          17 14 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 14 6 -1.</_>
        <_>
          0 0 7 3 2.</_>
        <_>
          7 3 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 9 4 -1.</_>
        <_>
          7 3 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 16 7 8 -1.</_>
        <_>
          5 20 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 24 15 -1.</_>
        <_>
          8 12 8 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 22 16 -1.</_>
        <_>
          1 11 22 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 12 -1.</_>
        <_>
          0 6 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 20 4 -1.</_>
        <_>
          0 8 10 2 2.</_>
        <_>
          10 10 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 7 4 -1.</_>
        <_>
          9 17 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 24 4 1 -1.</_>
        <_>
          2 24 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 8 23 -1.</_>
        <_>
          13 2 4 23 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 17 23 8 -1.</_>
        <_>
          0 21 23 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 7 2 -1.</_>
        <_>
          13 16 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 19 4 4 -1.</_>
        <_>
          4 21 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 6 3 -1.</_>
        <_>
          14 8 2 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 7 3 -1.</_>
        <_>
          12 7 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 1 3 12 -1.</_>
        <_>
          20 7 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 10 10 -1.</_>
        <_>
          14 6 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 12 4 -1.</_>
        <_>
          1 2 6 2 2.</_>
        <_>
          7 4 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 10 15 -1.</_>
        <_>
          11 10 5 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 2 2 14 -1.</_>
        <_>
          22 2 1 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 9 22 -1.</_>
        <_>
          6 3 3 22 3.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
