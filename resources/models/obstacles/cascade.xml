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
  <stageNum>12</stageNum>
  <stages>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-2.0830156803131104e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 1.7700569331645966e-01</internalNodes>
          <leafValues>
            -1.9566817581653595e-01 7.4768984317779541e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 6.7529484629631042e-02</internalNodes>
          <leafValues>
            1.9624811410903931e-01 -7.1544432640075684e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -4.7208189964294434e-02</internalNodes>
          <leafValues>
            -7.4038463830947876e-01 1.9611747562885284e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 1.3173848390579224e-01</internalNodes>
          <leafValues>
            -1.7981940507888794e-01 4.8073700070381165e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 2.5417413562536240e-02</internalNodes>
          <leafValues>
            1.4745634794235229e-01 -4.7262847423553467e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 -2.5122598744928837e-03</internalNodes>
          <leafValues>
            -4.9489253759384155e-01 1.1980198323726654e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -3.9618574082851410e-02</internalNodes>
          <leafValues>
            3.6605569720268250e-01 -1.5078900754451752e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 4.3180596828460693e-01</internalNodes>
          <leafValues>
            -8.7963774800300598e-02 6.5353244543075562e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -4.6710544265806675e-03</internalNodes>
          <leafValues>
            1.8699868023395538e-01 -2.4566859006881714e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -2.2368999198079109e-02</internalNodes>
          <leafValues>
            4.9478343129158020e-01 -1.0888112336397171e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -3.2419450581073761e-02</internalNodes>
          <leafValues>
            -7.8796327114105225e-01 5.5250428617000580e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -1.6411760821938515e-02</internalNodes>
          <leafValues>
            1.5134887397289276e-01 -2.5852033495903015e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 4.0980771183967590e-02</internalNodes>
          <leafValues>
            -7.9428486526012421e-02 5.8878427743911743e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 -9.9872900173068047e-03</internalNodes>
          <leafValues>
            2.0645160973072052e-01 -1.6475768387317657e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 4.5247882604598999e-02</internalNodes>
          <leafValues>
            -1.0492508113384247e-01 3.4369841217994690e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -3.5158891114406288e-04</internalNodes>
          <leafValues>
            -3.0915603041648865e-01 9.7787596285343170e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 8.2464754581451416e-02</internalNodes>
          <leafValues>
            6.1608076095581055e-02 -5.4616409540176392e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -3.5534179769456387e-03</internalNodes>
          <leafValues>
            1.4627042412757874e-01 -2.0309498906135559e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -2.1535536274313927e-02</internalNodes>
          <leafValues>
            3.0569076538085938e-01 -1.3253958523273468e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -3.3835239708423615e-02</internalNodes>
          <leafValues>
            -5.0353193283081055e-01 6.4721442759037018e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -1.3407053425908089e-02</internalNodes>
          <leafValues>
            1.6804303228855133e-01 -1.7709068953990936e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 1.1105834506452084e-02</internalNodes>
          <leafValues>
            1.5149764716625214e-01 -1.8340326845645905e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 2.6198411360383034e-02</internalNodes>
          <leafValues>
            -1.0153787583112717e-01 3.0807471275329590e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -1.8593454733490944e-02</internalNodes>
          <leafValues>
            2.7853012084960938e-01 -1.0406724363565445e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 -2.5821726769208908e-02</internalNodes>
          <leafValues>
            3.9945417642593384e-01 -6.0922898352146149e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 7.2452872991561890e-03</internalNodes>
          <leafValues>
            -1.8805208802223206e-01 1.8333321809768677e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 7.3914438486099243e-02</internalNodes>
          <leafValues>
            5.5731635540723801e-02 -4.9314403533935547e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -7.0036143064498901e-02</internalNodes>
          <leafValues>
            -4.9393263459205627e-01 4.8044390976428986e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 -1.7424344550818205e-03</internalNodes>
          <leafValues>
            1.3221789896488190e-01 -1.9113144278526306e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -3.4557219594717026e-02</internalNodes>
          <leafValues>
            3.8400256633758545e-01 -6.6987991333007812e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 2.7985759079456329e-02</internalNodes>
          <leafValues>
            -3.9881974458694458e-02 5.8494597673416138e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 1.9734703004360199e-02</internalNodes>
          <leafValues>
            3.9535332471132278e-02 -6.5295910835266113e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 1.2766044586896896e-02</internalNodes>
          <leafValues>
            -4.9948792904615402e-02 4.9469399452209473e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 9.2464573681354523e-03</internalNodes>
          <leafValues>
            3.1843394041061401e-02 -7.1576678752899170e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -1.9346948713064194e-02</internalNodes>
          <leafValues>
            -2.4237282574176788e-01 8.8858395814895630e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 -1.2760302983224392e-02</internalNodes>
          <leafValues>
            1.7709650099277496e-01 -1.3509917259216309e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 2.2233355790376663e-02</internalNodes>
          <leafValues>
            6.6312201321125031e-02 -3.5847628116607666e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 2.5905435904860497e-02</internalNodes>
          <leafValues>
            -7.1700274944305420e-02 3.4286487102508545e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -2.2007783409208059e-03</internalNodes>
          <leafValues>
            1.9051413238048553e-01 -1.1893518269062042e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -1.4973445795476437e-03</internalNodes>
          <leafValues>
            1.8131582438945770e-01 -1.0550838708877563e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 1.2773692607879639e-02</internalNodes>
          <leafValues>
            -5.1302630454301834e-02 3.8743385672569275e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -2.6513682678341866e-02</internalNodes>
          <leafValues>
            1.9940561056137085e-01 -1.0819974541664124e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 1.2206174433231354e-01</internalNodes>
          <leafValues>
            -1.6099432110786438e-01 1.6391578316688538e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 -3.0848544090986252e-02</internalNodes>
          <leafValues>
            4.5441472530364990e-01 -4.5405000448226929e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -3.1987447291612625e-02</internalNodes>
          <leafValues>
            -6.9003057479858398e-01 3.6091048270463943e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -4.2500846087932587e-02</internalNodes>
          <leafValues>
            2.9494613409042358e-01 -6.8647861480712891e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 2.0493767224252224e-03</internalNodes>
          <leafValues>
            -9.5322571694850922e-02 2.0240005850791931e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 2.8705712407827377e-02</internalNodes>
          <leafValues>
            2.6408117264509201e-02 -7.6030832529067993e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -6.7520309239625931e-03</internalNodes>
          <leafValues>
            2.1643640100955963e-01 -9.2274434864521027e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 7.5711281970143318e-03</internalNodes>
          <leafValues>
            -5.8964494615793228e-02 3.3206853270530701e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 1.0399227961897850e-02</internalNodes>
          <leafValues>
            -1.2187801301479340e-01 1.6503369808197021e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 4.1139069944620132e-03</internalNodes>
          <leafValues>
            5.2015457302331924e-02 -4.0257555246353149e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 2.5055956840515137e-01</internalNodes>
          <leafValues>
            -4.8063486814498901e-02 4.1707947850227356e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 1.5642648562788963e-02</internalNodes>
          <leafValues>
            -7.1402132511138916e-02 2.5660699605941772e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 5.8377915993332863e-03</internalNodes>
          <leafValues>
            7.7674970030784607e-02 -2.7294662594795227e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -2.7743520215153694e-02</internalNodes>
          <leafValues>
            -2.4100971221923828e-01 8.8172174990177155e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 8.5341650992631912e-03</internalNodes>
          <leafValues>
            7.0345938205718994e-02 -2.8780984878540039e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -5.2778027020394802e-03</internalNodes>
          <leafValues>
            2.9365715384483337e-01 -6.5079040825366974e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 -1.6204263269901276e-01</internalNodes>
          <leafValues>
            -6.2579786777496338e-01 2.9139950871467590e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 -3.9876982569694519e-02</internalNodes>
          <leafValues>
            2.4225924909114838e-01 -8.9254364371299744e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.7222023010253906e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 59 9.9667951464653015e-02</internalNodes>
          <leafValues>
            -1.8121095001697540e-01 6.1883735656738281e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 2.4841022677719593e-03</internalNodes>
          <leafValues>
            -4.1562840342521667e-01 1.6360417008399963e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 3.2052874565124512e-02</internalNodes>
          <leafValues>
            1.3052177429199219e-01 -4.8487198352813721e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 6.2441445887088776e-02</internalNodes>
          <leafValues>
            -9.5280602574348450e-02 5.4519969224929810e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 2.2427609562873840e-01</internalNodes>
          <leafValues>
            -1.1723214387893677e-01 5.2301865816116333e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -4.0492899715900421e-02</internalNodes>
          <leafValues>
            -4.8049733042716980e-01 9.3348719179630280e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -7.9001061385497451e-04</internalNodes>
          <leafValues>
            1.4482758939266205e-01 -3.0307203531265259e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -4.8758845776319504e-02</internalNodes>
          <leafValues>
            3.1034719944000244e-01 -1.3092969357967377e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 4.8407353460788727e-02</internalNodes>
          <leafValues>
            -1.0545867681503296e-01 3.7162235379219055e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 -4.4171800836920738e-03</internalNodes>
          <leafValues>
            1.6690967977046967e-01 -2.1237227320671082e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 5.2922535687685013e-02</internalNodes>
          <leafValues>
            -6.2915697693824768e-02 6.1807680130004883e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 -1.3741550967097282e-02</internalNodes>
          <leafValues>
            3.3171293139457703e-01 -8.9157007634639740e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 1.9432672858238220e-01</internalNodes>
          <leafValues>
            -6.7738041281700134e-02 4.5288074016571045e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 1.5826027840375900e-02</internalNodes>
          <leafValues>
            -8.0921754240989685e-02 3.0399507284164429e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -1.1918155360035598e-04</internalNodes>
          <leafValues>
            -2.7733427286148071e-01 9.5983788371086121e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 -1.7472773790359497e-02</internalNodes>
          <leafValues>
            2.4098804593086243e-01 -1.0388801246881485e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -1.9414214417338371e-02</internalNodes>
          <leafValues>
            1.6408348083496094e-01 -1.6238005459308624e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 2.0220343023538589e-02</internalNodes>
          <leafValues>
            -1.1223524063825607e-01 2.9832375049591064e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 -2.2281003184616566e-03</internalNodes>
          <leafValues>
            1.4768153429031372e-01 -1.6371488571166992e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -2.1625611931085587e-02</internalNodes>
          <leafValues>
            3.0039215087890625e-01 -8.6235277354717255e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 1.0639078170061111e-01</internalNodes>
          <leafValues>
            -5.5013444274663925e-02 3.6980858445167542e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 -9.9423490464687347e-03</internalNodes>
          <leafValues>
            2.6899686455726624e-01 -8.8768362998962402e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 -2.7850042097270489e-03</internalNodes>
          <leafValues>
            1.3996315002441406e-01 -1.7094011604785919e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -4.8052757978439331e-02</internalNodes>
          <leafValues>
            2.4081212282180786e-01 -9.4068527221679688e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 5.2518628537654877e-02</internalNodes>
          <leafValues>
            3.4485850483179092e-02 -5.9530478715896606e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 1.2130406685173512e-03</internalNodes>
          <leafValues>
            -1.1984250694513321e-01 1.8476270139217377e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 4.6488560736179352e-02</internalNodes>
          <leafValues>
            5.1750585436820984e-02 -3.6640903353691101e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 2.2029648534953594e-03</internalNodes>
          <leafValues>
            -1.2569227814674377e-01 1.3954287767410278e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 -1.1011787690222263e-02</internalNodes>
          <leafValues>
            2.0303328335285187e-01 -9.8927639424800873e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 6.2286900356411934e-03</internalNodes>
          <leafValues>
            -7.4664846062660217e-02 2.5527060031890869e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 -1.7223484814167023e-02</internalNodes>
          <leafValues>
            2.1391034126281738e-01 -1.1732814460992813e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 1.9882202148437500e-02</internalNodes>
          <leafValues>
            -9.0802066028118134e-02 2.4603964388370514e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 -1.4586485922336578e-02</internalNodes>
          <leafValues>
            1.9700637459754944e-01 -9.0233884751796722e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 -7.0074899122118950e-03</internalNodes>
          <leafValues>
            9.1571412980556488e-02 -1.9848595559597015e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 2.6613363996148109e-02</internalNodes>
          <leafValues>
            -3.2489240169525146e-02 6.9393956661224365e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 9.2738918960094452e-02</internalNodes>
          <leafValues>
            2.6582039892673492e-02 -8.2735955715179443e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 1.5185480937361717e-02</internalNodes>
          <leafValues>
            -4.3434470891952515e-02 3.9461198449134827e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -8.0871656537055969e-02</internalNodes>
          <leafValues>
            -7.1395403146743774e-01 2.3243455216288567e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 -4.3019309639930725e-01</internalNodes>
          <leafValues>
            8.8157910108566284e-01 -2.2057030349969864e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 4.6181632205843925e-03</internalNodes>
          <leafValues>
            -5.5282056331634521e-02 2.7557241916656494e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 -1.1241754516959190e-02</internalNodes>
          <leafValues>
            -4.6815681457519531e-01 4.0239509195089340e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 5.3089365363121033e-02</internalNodes>
          <leafValues>
            -2.7211977168917656e-02 6.7666500806808472e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 -1.7206018092110753e-03</internalNodes>
          <leafValues>
            1.2960471212863922e-01 -1.3503567874431610e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 -1.1275646276772022e-02</internalNodes>
          <leafValues>
            -5.0247669219970703e-01 3.2986283302307129e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -2.9247565194964409e-02</internalNodes>
          <leafValues>
            -3.5739880800247192e-01 4.3958738446235657e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -1.0533923283219337e-02</internalNodes>
          <leafValues>
            2.2029581665992737e-01 -7.4621900916099548e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 1.2107229232788086e-01</internalNodes>
          <leafValues>
            -7.0488505065441132e-02 2.6104947924613953e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 1.8899131566286087e-02</internalNodes>
          <leafValues>
            -4.5372802764177322e-02 3.4799042344093323e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 -2.6632178574800491e-02</internalNodes>
          <leafValues>
            2.2933110594749451e-01 -7.1371152997016907e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 -7.0573650300502777e-03</internalNodes>
          <leafValues>
            1.3424304127693176e-01 -1.3109257817268372e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 -1.2828493118286133e-01</internalNodes>
          <leafValues>
            -2.9034814238548279e-01 5.8787859976291656e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 2.9548094607889652e-03</internalNodes>
          <leafValues>
            8.3126641809940338e-02 -2.0547145605087280e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 -2.8614711016416550e-02</internalNodes>
          <leafValues>
            1.8398682773113251e-01 -9.6829824149608612e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 4.6623211354017258e-02</internalNodes>
          <leafValues>
            6.0764241963624954e-02 -2.7184602618217468e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 4.1535995900630951e-02</internalNodes>
          <leafValues>
            -8.9422836899757385e-02 1.7934742569923401e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 1.7315192148089409e-02</internalNodes>
          <leafValues>
            4.2498897761106491e-02 -3.6453586816787720e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 -1.1475613340735435e-02</internalNodes>
          <leafValues>
            -3.2377207279205322e-01 4.4185947626829147e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 2.0583506557159126e-04</internalNodes>
          <leafValues>
            -1.0232535004615784e-01 1.4450329542160034e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 2.7020111680030823e-02</internalNodes>
          <leafValues>
            -2.6000898331403732e-02 5.3941887617111206e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 -1.8126624636352062e-03</internalNodes>
          <leafValues>
            9.1028921306133270e-02 -1.7874193191528320e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.8636131286621094e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 119 1.4309024810791016e-01</internalNodes>
          <leafValues>
            -1.3753169775009155e-01 6.9375431537628174e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 -1.2053409591317177e-04</internalNodes>
          <leafValues>
            1.5849052369594574e-01 -3.6086747050285339e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 4.9074539542198181e-01</internalNodes>
          <leafValues>
            -7.7612489461898804e-02 6.3122600317001343e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 -6.9788968563079834e-01</internalNodes>
          <leafValues>
            8.5983842611312866e-01 -4.5496232807636261e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 8.2600703462958336e-03</internalNodes>
          <leafValues>
            -3.2157281041145325e-01 1.4174233376979828e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 1.4774966239929199e-01</internalNodes>
          <leafValues>
            -6.1019726097583771e-02 5.8796817064285278e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 -1.5285264700651169e-02</internalNodes>
          <leafValues>
            1.8833041191101074e-01 -2.0902459323406219e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 -1.3893058523535728e-02</internalNodes>
          <leafValues>
            2.9870295524597168e-01 -1.1356446892023087e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 -8.2875281572341919e-02</internalNodes>
          <leafValues>
            2.9830849170684814e-01 -1.1432721465826035e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 3.9658136665821075e-02</internalNodes>
          <leafValues>
            -9.5300547778606415e-02 3.8009518384933472e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 2.8340876102447510e-01</internalNodes>
          <leafValues>
            -5.5323347449302673e-02 5.0356280803680420e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 4.6036291122436523e-01</internalNodes>
          <leafValues>
            -5.5835612118244171e-02 4.8451948165893555e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 4.5981340110301971e-02</internalNodes>
          <leafValues>
            8.7549895048141479e-02 -3.0479541420936584e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 -1.7240703105926514e-02</internalNodes>
          <leafValues>
            -3.4528833627700806e-01 7.7670194208621979e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 -8.4102004766464233e-03</internalNodes>
          <leafValues>
            2.2019247710704803e-01 -1.1308066546916962e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 -1.4178873971104622e-02</internalNodes>
          <leafValues>
            2.4898627400398254e-01 -1.0310238599777222e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 1.8226521089673042e-02</internalNodes>
          <leafValues>
            -6.2465634196996689e-02 3.5477226972579956e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 -1.8247518688440323e-02</internalNodes>
          <leafValues>
            -4.6760910749435425e-01 4.6073831617832184e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 -7.9507129266858101e-03</internalNodes>
          <leafValues>
            2.3239891231060028e-01 -9.2076323926448822e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 3.9549671113491058e-02</internalNodes>
          <leafValues>
            2.8846824541687965e-02 -7.0355832576751709e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 1.7162058502435684e-02</internalNodes>
          <leafValues>
            -6.8013131618499756e-02 3.1564354896545410e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 -8.4184650331735611e-03</internalNodes>
          <leafValues>
            1.7788712680339813e-01 -1.5409749746322632e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 5.5512681603431702e-02</internalNodes>
          <leafValues>
            4.1820544749498367e-02 -5.1925915479660034e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 -2.9772605746984482e-02</internalNodes>
          <leafValues>
            -4.4059383869171143e-01 4.1856564581394196e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 -4.0856875479221344e-02</internalNodes>
          <leafValues>
            2.8963562846183777e-01 -7.6157204806804657e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 -4.7247861512005329e-03</internalNodes>
          <leafValues>
            1.3869667053222656e-01 -1.3932055234909058e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 2.0092381164431572e-02</internalNodes>
          <leafValues>
            -6.4753569662570953e-02 2.7781662344932556e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 -3.0419245362281799e-02</internalNodes>
          <leafValues>
            2.2476975619792938e-01 -8.6640954017639160e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 -1.2613993138074875e-02</internalNodes>
          <leafValues>
            2.2117683291435242e-01 -7.6406218111515045e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 1.5072974376380444e-02</internalNodes>
          <leafValues>
            3.7959445267915726e-02 -5.5626350641250610e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 -2.0718034356832504e-02</internalNodes>
          <leafValues>
            -4.7028133273124695e-01 3.1684793531894684e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 -1.4222547411918640e-02</internalNodes>
          <leafValues>
            3.4214878082275391e-01 -5.2714560180902481e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 1.2804111838340759e-01</internalNodes>
          <leafValues>
            -6.4338043332099915e-02 2.4484343826770782e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 -4.1779186576604843e-03</internalNodes>
          <leafValues>
            1.5789815783500671e-01 -1.1466542631387711e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 1.1766636744141579e-02</internalNodes>
          <leafValues>
            -8.2447797060012817e-02 2.4814449250698090e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 -2.2442461922764778e-03</internalNodes>
          <leafValues>
            1.6224701702594757e-01 -1.1062465608119965e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 -3.9800453931093216e-02</internalNodes>
          <leafValues>
            -7.7552211284637451e-01 2.1811535581946373e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 1.4563471078872681e-02</internalNodes>
          <leafValues>
            -4.2539395391941071e-02 4.1903087496757507e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 -2.9201703146100044e-03</internalNodes>
          <leafValues>
            1.2080858647823334e-01 -1.4516028761863708e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 3.3694420009851456e-02</internalNodes>
          <leafValues>
            3.2533790916204453e-02 -4.7893330454826355e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 -1.0693645104765892e-02</internalNodes>
          <leafValues>
            2.4808926880359650e-01 -6.5704435110092163e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 2.3582922294735909e-03</internalNodes>
          <leafValues>
            -1.0072097182273865e-01 1.5584981441497803e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 -6.8725612945854664e-03</internalNodes>
          <leafValues>
            1.9348099827766418e-01 -8.4562607109546661e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 3.6276930570602417e-01</internalNodes>
          <leafValues>
            -3.7051148712635040e-02 4.9918287992477417e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 -3.4732604399323463e-03</internalNodes>
          <leafValues>
            1.2910123169422150e-01 -1.2122918665409088e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 1.1986286845058203e-03</internalNodes>
          <leafValues>
            -1.2147960811853409e-01 1.2344226241111755e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 -2.4108245968818665e-02</internalNodes>
          <leafValues>
            -4.5026227831840515e-01 3.3012419939041138e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -4.0446822531521320e-03</internalNodes>
          <leafValues>
            2.4634976685047150e-01 -6.5748080611228943e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -1.0137879289686680e-02</internalNodes>
          <leafValues>
            2.2124576568603516e-01 -6.6865473985671997e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 2.0523266866803169e-02</internalNodes>
          <leafValues>
            -7.4620477855205536e-02 2.3284620046615601e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 -8.3571416325867176e-04</internalNodes>
          <leafValues>
            1.4633700251579285e-01 -1.0904014855623245e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 2.6750223711133003e-02</internalNodes>
          <leafValues>
            2.9896151274442673e-02 -5.2636331319808960e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 5.7052962481975555e-02</internalNodes>
          <leafValues>
            -6.7113719880580902e-02 2.3020450770854950e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 1.1694377288222313e-02</internalNodes>
          <leafValues>
            1.2354975193738937e-01 -1.3735982775688171e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 -3.1803227029740810e-03</internalNodes>
          <leafValues>
            1.2069569528102875e-01 -1.5657967329025269e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 2.8902282938361168e-02</internalNodes>
          <leafValues>
            -7.8093871474266052e-02 1.7888145148754120e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 -6.7044226452708244e-03</internalNodes>
          <leafValues>
            1.9159500300884247e-01 -7.2254322469234467e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 1.9040965707972646e-04</internalNodes>
          <leafValues>
            7.2978891432285309e-02 -1.7721933126449585e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 -1.8052812665700912e-02</internalNodes>
          <leafValues>
            -2.4954201281070709e-01 5.8736793696880341e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 -7.8871529549360275e-03</internalNodes>
          <leafValues>
            1.9723209738731384e-01 -8.1728778779506683e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.5539900064468384e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 177 1.0936321318149567e-01</internalNodes>
          <leafValues>
            -1.5204101800918579e-01 6.0281467437744141e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 3.6642812192440033e-02</internalNodes>
          <leafValues>
            -2.5174644589424133e-01 2.3629906773567200e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 -6.3041692972183228e-01</internalNodes>
          <leafValues>
            7.8729599714279175e-01 -5.3563266992568970e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 1.2989282608032227e-01</internalNodes>
          <leafValues>
            -1.1320042610168457e-01 4.3457072973251343e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 -2.6006306870840490e-04</internalNodes>
          <leafValues>
            1.2379219383001328e-01 -2.5986278057098389e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 -1.0582717508077621e-01</internalNodes>
          <leafValues>
            -3.4426039457321167e-01 9.0107485651969910e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 3.9328426122665405e-02</internalNodes>
          <leafValues>
            -6.8182952702045441e-02 4.5214956998825073e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 -6.7582903429865837e-03</internalNodes>
          <leafValues>
            1.5091337263584137e-01 -2.3189392685890198e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 -3.8334038108587265e-02</internalNodes>
          <leafValues>
            2.8840830922126770e-01 -9.9509380757808685e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 -7.0770354941487312e-03</internalNodes>
          <leafValues>
            2.0338626205921173e-01 -1.9274879992008209e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 4.5612922310829163e-01</internalNodes>
          <leafValues>
            -6.4445920288562775e-02 4.9841263890266418e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 3.1874619424343109e-02</internalNodes>
          <leafValues>
            -7.0116810500621796e-02 3.6534479260444641e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 -1.1186328716576099e-02</internalNodes>
          <leafValues>
            1.5079215168952942e-01 -1.9275371730327606e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 4.9601938575506210e-02</internalNodes>
          <leafValues>
            5.5276017636060715e-02 -4.8622214794158936e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 2.5269484519958496e-01</internalNodes>
          <leafValues>
            -4.8841588199138641e-02 5.0140416622161865e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 1.2018483877182007e-01</internalNodes>
          <leafValues>
            -3.2457359135150909e-02 5.6833755970001221e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 -5.5784787982702255e-02</internalNodes>
          <leafValues>
            1.7652717232704163e-01 -1.1381974816322327e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 3.7632070481777191e-02</internalNodes>
          <leafValues>
            -8.8145069777965546e-02 2.4530769884586334e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 3.5068593919277191e-02</internalNodes>
          <leafValues>
            8.5614532232284546e-02 -2.5362694263458252e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 -5.4082699120044708e-02</internalNodes>
          <leafValues>
            1.9118939340114594e-01 -9.8673336207866669e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 2.2758364677429199e-02</internalNodes>
          <leafValues>
            -1.5945105254650116e-01 1.2990823388099670e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 -2.2448718547821045e-02</internalNodes>
          <leafValues>
            -5.2383720874786377e-01 3.2347910106182098e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 -1.3012837618589401e-02</internalNodes>
          <leafValues>
            2.7102416753768921e-01 -6.3796117901802063e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 -3.5574883222579956e-02</internalNodes>
          <leafValues>
            2.3456652462482452e-01 -7.2479158639907837e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 7.5029261410236359e-02</internalNodes>
          <leafValues>
            2.8875779360532761e-02 -6.3800972700119019e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 1.0040830820798874e-02</internalNodes>
          <leafValues>
            -4.7283578664064407e-02 3.7788438796997070e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 1.0419996455311775e-02</internalNodes>
          <leafValues>
            4.6014688909053802e-02 -3.7945917248725891e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 4.3418638408184052e-02</internalNodes>
          <leafValues>
            3.1340740621089935e-02 -5.0584274530410767e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 1.4551065862178802e-02</internalNodes>
          <leafValues>
            -7.3057286441326141e-02 2.2704395651817322e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 8.7481841444969177e-02</internalNodes>
          <leafValues>
            -5.5188473314046860e-02 2.8274765610694885e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 1.9228953123092651e-01</internalNodes>
          <leafValues>
            -1.6296546906232834e-02 8.6849963665008545e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 -6.3449963927268982e-03</internalNodes>
          <leafValues>
            1.1230711638927460e-01 -1.3141906261444092e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 -9.4443298876285553e-03</internalNodes>
          <leafValues>
            -3.7629607319831848e-01 4.5528963208198547e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 1.6791868954896927e-02</internalNodes>
          <leafValues>
            -3.7899121642112732e-02 4.6375295519828796e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 -1.9687667489051819e-02</internalNodes>
          <leafValues>
            2.0900085568428040e-01 -7.3328569531440735e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 -2.2485097870230675e-03</internalNodes>
          <leafValues>
            1.2285803258419037e-01 -1.3562045991420746e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 -1.9781298935413361e-02</internalNodes>
          <leafValues>
            -4.7108656167984009e-01 3.4178957343101501e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 -6.8789589405059814e-01</internalNodes>
          <leafValues>
            9.3763720989227295e-01 -1.7052736133337021e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 1.8050106242299080e-02</internalNodes>
          <leafValues>
            4.1804041713476181e-02 -3.4715449810028076e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 -7.1250885725021362e-02</internalNodes>
          <leafValues>
            -9.0508902072906494e-01 1.3282004743814468e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 -9.5990952104330063e-03</internalNodes>
          <leafValues>
            3.8902214169502258e-01 -3.8181666284799576e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 1.6254544258117676e-02</internalNodes>
          <leafValues>
            -1.0914356261491776e-01 1.4353626966476440e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 3.4362569451332092e-02</internalNodes>
          <leafValues>
            3.6277499049901962e-02 -3.9417672157287598e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 1.0338407009840012e-02</internalNodes>
          <leafValues>
            -4.2845532298088074e-02 3.4907603263854980e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 2.0711574703454971e-02</internalNodes>
          <leafValues>
            2.5885133072733879e-02 -5.6316137313842773e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 -2.0280806347727776e-02</internalNodes>
          <leafValues>
            2.1170209348201752e-01 -7.4709117412567139e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 -4.0669701993465424e-03</internalNodes>
          <leafValues>
            1.1417969316244125e-01 -1.3282051682472229e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 -1.7111162887886167e-03</internalNodes>
          <leafValues>
            2.5716826319694519e-01 -5.7959441095590591e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 1.4392179250717163e-01</internalNodes>
          <leafValues>
            -4.3352220207452774e-02 3.4136745333671570e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 226 1.6075125336647034e-01</internalNodes>
          <leafValues>
            -5.2828721702098846e-02 2.6884561777114868e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 227 -2.0923629403114319e-02</internalNodes>
          <leafValues>
            1.9010664522647858e-01 -9.0050473809242249e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 1.1887311004102230e-02</internalNodes>
          <leafValues>
            -3.9859652519226074e-02 3.6400443315505981e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 4.1255760192871094e-01</internalNodes>
          <leafValues>
            -2.8751036152243614e-02 4.3933695554733276e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 -1.7471816390752792e-02</internalNodes>
          <leafValues>
            4.1057783365249634e-01 -3.0369695276021957e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 231 -5.9776967391371727e-03</internalNodes>
          <leafValues>
            1.0881710797548294e-01 -1.2059948593378067e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 -1.1847143061459064e-02</internalNodes>
          <leafValues>
            2.2498688101768494e-01 -6.8417787551879883e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 6.4976662397384644e-02</internalNodes>
          <leafValues>
            2.4394111707806587e-02 -5.8923196792602539e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 9.8696248605847359e-03</internalNodes>
          <leafValues>
            -9.0503565967082977e-02 1.5117920935153961e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 2.6866510510444641e-02</internalNodes>
          <leafValues>
            -4.5924488455057144e-02 3.2073721289634705e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 -9.3380724138114601e-05</internalNodes>
          <leafValues>
            1.4982931315898895e-01 -8.8292896747589111e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.7267601490020752e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 237 9.2453002929687500e-02</internalNodes>
          <leafValues>
            -1.8254075944423676e-01 5.1557278633117676e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 238 -3.6696682218462229e-04</internalNodes>
          <leafValues>
            1.2660333514213562e-01 -3.8015544414520264e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 2.1275255084037781e-01</internalNodes>
          <leafValues>
            -1.0547748208045959e-01 4.1006770730018616e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 -6.9872885942459106e-01</internalNodes>
          <leafValues>
            8.3662885427474976e-01 -4.8635948449373245e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 4.2987298220396042e-03</internalNodes>
          <leafValues>
            -3.2022792100906372e-01 1.3622547686100006e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 -4.7975089401006699e-02</internalNodes>
          <leafValues>
            -4.4993597269058228e-01 4.8707194626331329e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 -2.8658460360020399e-03</internalNodes>
          <leafValues>
            1.2101519107818604e-01 -1.8856681883335114e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 243 -2.1919161081314087e-02</internalNodes>
          <leafValues>
            2.5579723715782166e-01 -1.0625395178794861e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 1.7903646826744080e-01</internalNodes>
          <leafValues>
            -8.0728314816951752e-02 3.9745974540710449e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 1.6060352325439453e-02</internalNodes>
          <leafValues>
            -1.5146510303020477e-01 1.6440509259700775e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 -2.7101863175630569e-02</internalNodes>
          <leafValues>
            2.1989549696445465e-01 -9.6835918724536896e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 -8.0646472051739693e-03</internalNodes>
          <leafValues>
            2.1845760941505432e-01 -1.0979755967855453e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 247 1.1263314634561539e-02</internalNodes>
          <leafValues>
            -1.3330577313899994e-01 1.4966849982738495e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 248 5.8110654354095459e-02</internalNodes>
          <leafValues>
            6.2509380280971527e-02 -3.7684118747711182e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 -1.2103145942091942e-02</internalNodes>
          <leafValues>
            -2.5333744287490845e-01 7.8756682574748993e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 250 6.9314128160476685e-01</internalNodes>
          <leafValues>
            -5.0077918916940689e-02 4.4106277823448181e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 251 -8.5237389430403709e-03</internalNodes>
          <leafValues>
            2.0806224644184113e-01 -9.2919066548347473e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 -4.5019000768661499e-02</internalNodes>
          <leafValues>
            2.2563384473323822e-01 -8.6479328572750092e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 -2.7098827064037323e-02</internalNodes>
          <leafValues>
            2.6947480440139771e-01 -7.0713683962821960e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 -6.8551576696336269e-03</internalNodes>
          <leafValues>
            1.3519512116909027e-01 -1.6831430792808533e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 1.1935070157051086e-01</internalNodes>
          <leafValues>
            -6.2150452286005020e-02 3.8322362303733826e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 256 1.4262752607464790e-02</internalNodes>
          <leafValues>
            -5.9261012822389603e-02 3.4063857793807983e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 257 -9.7902240231633186e-03</internalNodes>
          <leafValues>
            -5.6537407636642456e-01 3.3619925379753113e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 -3.0950520187616348e-02</internalNodes>
          <leafValues>
            -5.6293004751205444e-01 2.6096999645233154e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 -1.3275755569338799e-02</internalNodes>
          <leafValues>
            -2.9335731267929077e-01 5.2935067564249039e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 260 6.3233857508748770e-04</internalNodes>
          <leafValues>
            6.9868937134742737e-02 -2.4091868102550507e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 2.4039633572101593e-02</internalNodes>
          <leafValues>
            -2.7020743116736412e-02 6.1982560157775879e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 6.5327018499374390e-02</internalNodes>
          <leafValues>
            2.2092446684837341e-02 -8.0119794607162476e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 1.0378669016063213e-02</internalNodes>
          <leafValues>
            -7.7235244214534760e-02 1.9768318533897400e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 1.2082023546099663e-02</internalNodes>
          <leafValues>
            -7.8205168247222900e-02 2.0116940140724182e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 265 -7.8476574271917343e-03</internalNodes>
          <leafValues>
            1.8843133747577667e-01 -8.6550302803516388e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 266 5.5272632744163275e-04</internalNodes>
          <leafValues>
            1.6106760501861572e-01 -1.0662054270505905e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 267 -2.9964097775518894e-03</internalNodes>
          <leafValues>
            1.3126999139785767e-01 -1.3995210826396942e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 -6.6998666152358055e-03</internalNodes>
          <leafValues>
            1.9938834011554718e-01 -8.2609646022319794e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 4.6890556812286377e-02</internalNodes>
          <leafValues>
            2.2370481863617897e-02 -7.3460781574249268e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 270 4.8603448085486889e-03</internalNodes>
          <leafValues>
            -6.0788139700889587e-02 2.6638126373291016e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 3.9306282997131348e-02</internalNodes>
          <leafValues>
            2.7652997523546219e-02 -5.3102195262908936e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 4.0545994415879250e-03</internalNodes>
          <leafValues>
            -8.6554564535617828e-02 1.6948170959949493e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 4.1444788803346455e-04</internalNodes>
          <leafValues>
            6.5728522837162018e-02 -2.0373292267322540e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 273 4.0779113769531250e-03</internalNodes>
          <leafValues>
            -8.2786880433559418e-02 1.6558463871479034e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 274 -1.2713959440588951e-02</internalNodes>
          <leafValues>
            -5.7102322578430176e-01 2.4390110746026039e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 275 -4.1989097371697426e-03</internalNodes>
          <leafValues>
            9.4371996819972992e-02 -1.4528796076774597e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 -1.6098694875836372e-02</internalNodes>
          <leafValues>
            2.1098487079143524e-01 -8.4621831774711609e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 -2.9549002647399902e-03</internalNodes>
          <leafValues>
            1.6462054848670959e-01 -1.0750090330839157e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 1.5738142654299736e-02</internalNodes>
          <leafValues>
            -9.7576715052127838e-02 1.8435253202915192e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 279 7.4903341010212898e-03</internalNodes>
          <leafValues>
            1.1254237592220306e-01 -1.5166480839252472e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 -3.6569910589605570e-03</internalNodes>
          <leafValues>
            1.2987411022186279e-01 -1.6120639443397522e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 -2.1603852510452271e-02</internalNodes>
          <leafValues>
            -3.1380796432495117e-01 4.4713050127029419e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 282 7.8484993427991867e-03</internalNodes>
          <leafValues>
            3.3716175705194473e-02 -4.0829399228096008e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 283 -3.5246022045612335e-02</internalNodes>
          <leafValues>
            2.3066194355487823e-01 -6.0032408684492111e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 284 -2.7859801054000854e-01</internalNodes>
          <leafValues>
            5.5862724781036377e-01 -2.4358946830034256e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 285 -1.2136207893490791e-02</internalNodes>
          <leafValues>
            -2.1338985860347748e-01 6.7525818943977356e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 286 5.4544797167181969e-03</internalNodes>
          <leafValues>
            -7.7835738658905029e-02 1.8415674567222595e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 287 -1.1968303471803665e-02</internalNodes>
          <leafValues>
            1.5838675200939178e-01 -8.5721649229526520e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 288 2.4908006191253662e-02</internalNodes>
          <leafValues>
            -7.5786031782627106e-02 1.9187282025814056e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 289 1.2642776593565941e-02</internalNodes>
          <leafValues>
            2.9755823314189911e-02 -4.6835678815841675e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 290 -5.7853078469634056e-03</internalNodes>
          <leafValues>
            1.9323022663593292e-01 -7.1936525404453278e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 291 -7.1250095963478088e-02</internalNodes>
          <leafValues>
            -8.3616590499877930e-01 1.7177756875753403e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 292 -6.7584286443889141e-03</internalNodes>
          <leafValues>
            2.0960380136966705e-01 -6.5047174692153931e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 293 -1.1127229779958725e-02</internalNodes>
          <leafValues>
            -3.0970603227615356e-01 4.0186900645494461e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.5465363264083862e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 294 9.0391263365745544e-02</internalNodes>
          <leafValues>
            -1.7606931924819946e-01 5.6949388980865479e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 295 1.9643800333142281e-03</internalNodes>
          <leafValues>
            1.2346760183572769e-01 -4.8962646722793579e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 296 5.3751599788665771e-01</internalNodes>
          <leafValues>
            -9.3047991394996643e-02 4.7452461719512939e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 297 7.4487119913101196e-02</internalNodes>
          <leafValues>
            -7.6389759778976440e-02 5.0610798597335815e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 298 -1.9913889467716217e-02</internalNodes>
          <leafValues>
            1.6711284220218658e-01 -1.9209261238574982e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 299 -1.5916489064693451e-02</internalNodes>
          <leafValues>
            2.5631025433540344e-01 -1.1974602937698364e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 300 -1.6229677945375443e-02</internalNodes>
          <leafValues>
            -4.8232346773147583e-01 5.9558916836977005e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 301 3.1121144071221352e-02</internalNodes>
          <leafValues>
            7.1263812482357025e-02 -3.6772102117538452e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 302 -2.8703268617391586e-02</internalNodes>
          <leafValues>
            1.9357335567474365e-01 -1.2878644466400146e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 303 -1.5443407755810767e-04</internalNodes>
          <leafValues>
            1.2444564700126648e-01 -1.9401404261589050e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 304 -3.6094658076763153e-02</internalNodes>
          <leafValues>
            2.1260018646717072e-01 -9.9815793335437775e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 305 3.4068742394447327e-01</internalNodes>
          <leafValues>
            -4.0163837373256683e-02 5.7358068227767944e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 8.2438848912715912e-03</internalNodes>
          <leafValues>
            -9.0799711644649506e-02 2.3878251016139984e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 307 -7.8355409204959869e-02</internalNodes>
          <leafValues>
            1.9069501757621765e-01 -9.3960270285606384e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 2.7613259851932526e-02</internalNodes>
          <leafValues>
            -7.6388612389564514e-02 2.4197201430797577e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 308 -1.9502498209476471e-02</internalNodes>
          <leafValues>
            1.7780306935310364e-01 -1.0944022983312607e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 309 3.0375223606824875e-02</internalNodes>
          <leafValues>
            -8.4450349211692810e-02 2.2454813122749329e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 310 4.4466659426689148e-02</internalNodes>
          <leafValues>
            -3.7273779511451721e-02 4.8834890127182007e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 311 -4.6010273508727551e-03</internalNodes>
          <leafValues>
            1.2513813376426697e-01 -1.3837912678718567e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 312 -1.5882829204201698e-02</internalNodes>
          <leafValues>
            4.2292919754981995e-01 -4.0287841111421585e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 313 -3.5203896462917328e-02</internalNodes>
          <leafValues>
            -4.6668994426727295e-01 3.7492249161005020e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 314 1.2618169188499451e-01</internalNodes>
          <leafValues>
            5.3606789559125900e-02 -2.9938337206840515e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 315 3.1234877184033394e-02</internalNodes>
          <leafValues>
            -6.2194086611270905e-02 2.7522757649421692e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 316 -5.3317181766033173e-02</internalNodes>
          <leafValues>
            1.7561757564544678e-01 -1.0119608789682388e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 317 -1.6391256824135780e-02</internalNodes>
          <leafValues>
            4.5077267289161682e-01 -3.7726745009422302e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 318 -6.0042915865778923e-03</internalNodes>
          <leafValues>
            1.2698642909526825e-01 -1.2107782065868378e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 319 -2.3982938379049301e-02</internalNodes>
          <leafValues>
            2.7588072419166565e-01 -6.1310496181249619e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 320 -1.0254282504320145e-02</internalNodes>
          <leafValues>
            1.9917979836463928e-01 -8.5823163390159607e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 321 -1.8759908154606819e-02</internalNodes>
          <leafValues>
            -6.9425404071807861e-01 2.6815997436642647e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 322 -4.6783238649368286e-03</internalNodes>
          <leafValues>
            -3.7600421905517578e-01 3.7508256733417511e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 323 -3.1340904533863068e-02</internalNodes>
          <leafValues>
            1.9332315027713776e-01 -7.2383113205432892e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 324 2.3956183344125748e-02</internalNodes>
          <leafValues>
            -6.9882519543170929e-02 1.9501154124736786e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 325 -8.7225306779146194e-03</internalNodes>
          <leafValues>
            1.8683701753616333e-01 -8.6688660085201263e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 326 -1.2790127098560333e-01</internalNodes>
          <leafValues>
            -7.0283651351928711e-01 1.9812567159533501e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 327 4.6239839866757393e-03</internalNodes>
          <leafValues>
            -7.9131059348583221e-02 1.7524792253971100e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 328 -7.4282884597778320e-03</internalNodes>
          <leafValues>
            -3.1302374601364136e-01 4.5472960919141769e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 329 -2.0809760317206383e-03</internalNodes>
          <leafValues>
            9.4104483723640442e-02 -1.3527606427669525e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 330 -6.6580586135387421e-02</internalNodes>
          <leafValues>
            -4.9134379625320435e-01 2.8534945100545883e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 331 -2.7145046740770340e-02</internalNodes>
          <leafValues>
            5.4721748828887939e-01 -2.7704901993274689e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 332 -3.3192723989486694e-02</internalNodes>
          <leafValues>
            -5.8275967836380005e-01 2.4337640032172203e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 333 -2.1669114939868450e-03</internalNodes>
          <leafValues>
            -2.5499758124351501e-01 4.6197764575481415e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 334 -1.5450010076165199e-02</internalNodes>
          <leafValues>
            2.0028203725814819e-01 -6.5307095646858215e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 335 1.1171343794558197e-04</internalNodes>
          <leafValues>
            -1.6706313192844391e-01 7.5586006045341492e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 336 -2.5630939006805420e-01</internalNodes>
          <leafValues>
            7.3039454221725464e-01 -1.8412962555885315e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 337 2.2715803980827332e-01</internalNodes>
          <leafValues>
            -3.0695056542754173e-02 3.6053144931793213e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 338 1.1634102091193199e-02</internalNodes>
          <leafValues>
            5.4003018885850906e-02 -2.4409185349941254e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 339 4.0611502528190613e-01</internalNodes>
          <leafValues>
            -1.6253121197223663e-02 8.9240670204162598e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 340 -1.2937284773215652e-03</internalNodes>
          <leafValues>
            2.1619825065135956e-01 -5.7454559952020645e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 341 4.1871462017297745e-02</internalNodes>
          <leafValues>
            -5.2603214979171753e-02 2.4031406641006470e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 342 -3.5454619210213423e-03</internalNodes>
          <leafValues>
            1.9177159667015076e-01 -6.3537076115608215e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 343 -1.9932016730308533e-03</internalNodes>
          <leafValues>
            1.5476396679878235e-01 -8.5500456392765045e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 344 1.0296308249235153e-01</internalNodes>
          <leafValues>
            1.6827650368213654e-02 -7.8206366300582886e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 345 -1.2189778499305248e-03</internalNodes>
          <leafValues>
            7.3247067630290985e-02 -1.5343980491161346e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 346 2.6959706097841263e-02</internalNodes>
          <leafValues>
            -2.8337985277175903e-02 4.2520275712013245e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 347 -2.4519364535808563e-01</internalNodes>
          <leafValues>
            -6.6946548223495483e-01 1.9147673621773720e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 7.3028254508972168e-01</internalNodes>
          <leafValues>
            -2.1989859640598297e-02 6.9178867340087891e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 349 2.6585742831230164e-02</internalNodes>
          <leafValues>
            1.4736139215528965e-02 -9.6832060813903809e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 350 -1.4380345121026039e-02</internalNodes>
          <leafValues>
            2.7040874958038330e-01 -4.5301891863346100e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 351 2.8647426515817642e-03</internalNodes>
          <leafValues>
            -6.7113444209098816e-02 1.6667532920837402e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 352 4.4710099697113037e-02</internalNodes>
          <leafValues>
            2.4658795446157455e-02 -4.8238235712051392e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.2820872068405151e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 353 4.8876628279685974e-02</internalNodes>
          <leafValues>
            -1.5015466511249542e-01 4.9872025847434998e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 354 -8.5391011089086533e-03</internalNodes>
          <leafValues>
            2.0176614820957184e-01 -2.6037314534187317e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 355 1.4131224155426025e-01</internalNodes>
          <leafValues>
            -1.0621540993452072e-01 3.7702381610870361e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 356 -2.8385609388351440e-01</internalNodes>
          <leafValues>
            6.6016346216201782e-01 -6.8368986248970032e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 357 3.8222938776016235e-02</internalNodes>
          <leafValues>
            9.3201130628585815e-02 -4.6768996119499207e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 358 -3.0401265248656273e-03</internalNodes>
          <leafValues>
            -4.2727062106132507e-01 8.2277812063694000e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 359 -3.1155603937804699e-03</internalNodes>
          <leafValues>
            1.4208219945430756e-01 -1.6098837554454803e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 360 8.3265990018844604e-02</internalNodes>
          <leafValues>
            -7.2619847953319550e-02 4.1725590825080872e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 361 2.3313447833061218e-01</internalNodes>
          <leafValues>
            -4.5326676219701767e-02 4.5251712203025818e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 362 1.0330119170248508e-02</internalNodes>
          <leafValues>
            -4.1122827678918839e-02 5.1447784900665283e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 363 -7.5545359868556261e-04</internalNodes>
          <leafValues>
            1.2781575322151184e-01 -1.6862048208713531e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 364 -9.1191530227661133e-03</internalNodes>
          <leafValues>
            2.1699002385139465e-01 -8.5099421441555023e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 365 2.7359890937805176e-01</internalNodes>
          <leafValues>
            -4.7247607260942459e-02 4.2418131232261658e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 366 -2.6670977473258972e-02</internalNodes>
          <leafValues>
            -4.2228013277053833e-01 4.4925767928361893e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 367 -2.9780048877000809e-02</internalNodes>
          <leafValues>
            -4.4114798307418823e-01 3.7589516490697861e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 368 -1.6982687637209892e-02</internalNodes>
          <leafValues>
            -3.6129540205001831e-01 4.6959329396486282e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 369 -3.4481198526918888e-03</internalNodes>
          <leafValues>
            2.2474636137485504e-01 -6.7430071532726288e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 370 -4.2472491040825844e-03</internalNodes>
          <leafValues>
            9.8640516400337219e-02 -1.5423212945461273e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 371 -3.8474082946777344e-02</internalNodes>
          <leafValues>
            2.8063610196113586e-01 -8.0841608345508575e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 372 -4.0081359446048737e-02</internalNodes>
          <leafValues>
            -3.0785039067268372e-01 5.1280979067087173e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 373 -1.0590052232146263e-02</internalNodes>
          <leafValues>
            1.8396325409412384e-01 -8.8390834629535675e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 374 5.7941153645515442e-03</internalNodes>
          <leafValues>
            6.0030985623598099e-02 -2.6780745387077332e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 375 1.4340111985802650e-02</internalNodes>
          <leafValues>
            -3.1067825853824615e-02 5.6364309787750244e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 376 -1.2039530556648970e-03</internalNodes>
          <leafValues>
            1.1777991801500320e-01 -1.3449461758136749e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 377 1.9678074866533279e-02</internalNodes>
          <leafValues>
            -5.5333584547042847e-02 2.8034943342208862e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 378 -2.8650513850152493e-03</internalNodes>
          <leafValues>
            -1.8174059689044952e-01 7.9874753952026367e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 379 -9.7325760871171951e-03</internalNodes>
          <leafValues>
            -2.6574954390525818e-01 5.5337209254503250e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 380 1.9656065851449966e-02</internalNodes>
          <leafValues>
            -4.2478840798139572e-02 3.2968047261238098e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 381 1.1865203082561493e-01</internalNodes>
          <leafValues>
            -6.4924769103527069e-02 2.4519617855548859e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 382 5.2460571750998497e-03</internalNodes>
          <leafValues>
            -1.1491625010967255e-01 1.2091389298439026e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 383 7.0911228656768799e-02</internalNodes>
          <leafValues>
            -2.7750352397561073e-02 5.2790337800979614e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 364 4.7460183501243591e-02</internalNodes>
          <leafValues>
            -5.1225163042545319e-02 2.7111846208572388e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 384 1.1879174970090389e-02</internalNodes>
          <leafValues>
            2.3267710581421852e-02 -6.0908675193786621e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 385 -1.0878586210310459e-02</internalNodes>
          <leafValues>
            3.2274860143661499e-01 -4.4073060154914856e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 386 -1.8340427428483963e-02</internalNodes>
          <leafValues>
            -6.1382764577865601e-01 2.2737976163625717e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 387 5.7722248136997223e-02</internalNodes>
          <leafValues>
            1.0964645072817802e-02 -9.6198379993438721e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 388 4.0820166468620300e-03</internalNodes>
          <leafValues>
            -7.4510343372821808e-02 1.7829422652721405e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 389 6.0700271278619766e-03</internalNodes>
          <leafValues>
            -4.8600088804960251e-02 2.4717450141906738e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 390 -1.3150201179087162e-02</internalNodes>
          <leafValues>
            3.6570960283279419e-01 -3.4059029072523117e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 391 1.4064225251786411e-04</internalNodes>
          <leafValues>
            -1.3703294098377228e-01 9.1470092535018921e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 392 5.9145484119653702e-03</internalNodes>
          <leafValues>
            -6.2033690512180328e-02 2.0111384987831116e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 393 -5.7991392910480499e-02</internalNodes>
          <leafValues>
            1.8260775506496429e-01 -6.8109855055809021e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 394 -4.9331076443195343e-02</internalNodes>
          <leafValues>
            -3.9886328577995300e-01 3.6112703382968903e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 395 -1.7646385356783867e-02</internalNodes>
          <leafValues>
            2.3033714294433594e-01 -5.7532019913196564e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 396 6.3547737896442413e-02</internalNodes>
          <leafValues>
            1.9256878644227982e-02 -7.2537273168563843e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 397 1.3245350122451782e-01</internalNodes>
          <leafValues>
            -5.8317769318819046e-02 2.4321408569812775e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 398 -2.1641957573592663e-03</internalNodes>
          <leafValues>
            1.7320562899112701e-01 -9.1046459972858429e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 377 -2.1587945520877838e-02</internalNodes>
          <leafValues>
            2.2351579368114471e-01 -6.1392448842525482e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 399 -2.3373081348836422e-03</internalNodes>
          <leafValues>
            9.5304988324642181e-02 -1.3277459144592285e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 400 -2.1259926259517670e-02</internalNodes>
          <leafValues>
            4.5141378045082092e-01 -3.1109428033232689e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 401 -7.6408511959016323e-03</internalNodes>
          <leafValues>
            -2.7433860301971436e-01 4.7689724713563919e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 402 3.7774203810840845e-03</internalNodes>
          <leafValues>
            -1.2195540219545364e-01 1.2730579078197479e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 403 4.9206536263227463e-02</internalNodes>
          <leafValues>
            1.7390271648764610e-02 -6.8320953845977783e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 404 -9.3333393335342407e-02</internalNodes>
          <leafValues>
            -3.5819879174232483e-01 3.0704928562045097e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 405 -8.5655432194471359e-03</internalNodes>
          <leafValues>
            -3.5831728577613831e-01 3.3322095870971680e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 406 2.7420127391815186e-01</internalNodes>
          <leafValues>
            -4.2993154376745224e-02 2.8744909167289734e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 407 -2.1930256858468056e-02</internalNodes>
          <leafValues>
            -5.2758777141571045e-01 2.2829990833997726e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 408 -4.0519377216696739e-03</internalNodes>
          <leafValues>
            2.2291518747806549e-01 -5.5276516824960709e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 409 8.8116771075874567e-04</internalNodes>
          <leafValues>
            -9.6940897405147552e-02 1.1352376639842987e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 410 -1.7767902463674545e-02</internalNodes>
          <leafValues>
            1.5994663536548615e-01 -7.2748035192489624e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.5157471895217896e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 411 9.0832516551017761e-02</internalNodes>
          <leafValues>
            -1.6844178736209869e-01 4.7034114599227905e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 412 -9.0496204793453217e-03</internalNodes>
          <leafValues>
            1.7347992956638336e-01 -2.9455715417861938e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 413 8.1748902797698975e-02</internalNodes>
          <leafValues>
            -9.7734175622463226e-02 3.3233395218849182e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 414 4.0528781712055206e-02</internalNodes>
          <leafValues>
            -7.8585490584373474e-02 4.1122832894325256e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 415 1.2081356346607208e-01</internalNodes>
          <leafValues>
            -2.0004095137119293e-01 1.5639664232730865e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 416 -7.9000722616910934e-03</internalNodes>
          <leafValues>
            -4.3448910117149353e-01 5.7867854833602905e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 417 2.8359185904264450e-02</internalNodes>
          <leafValues>
            6.3436523079872131e-02 -3.4133374691009521e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 418 6.4775846898555756e-02</internalNodes>
          <leafValues>
            -7.0620030164718628e-02 3.0980998277664185e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 419 -1.7117690294981003e-02</internalNodes>
          <leafValues>
            2.5871184468269348e-01 -1.0262228548526764e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 420 -9.5378234982490540e-03</internalNodes>
          <leafValues>
            1.4884205162525177e-01 -1.3979908823966980e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 421 -6.5810650587081909e-02</internalNodes>
          <leafValues>
            2.4400524795055389e-01 -9.8184600472450256e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 422 3.5940907895565033e-02</internalNodes>
          <leafValues>
            -5.7335570454597473e-02 3.1355077028274536e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 423 -1.3235876336693764e-02</internalNodes>
          <leafValues>
            3.8055354356765747e-01 -4.4335331767797470e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 424 8.1329513341188431e-03</internalNodes>
          <leafValues>
            -8.1893630325794220e-02 2.0116190612316132e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 425 -7.3029750585556030e-01</internalNodes>
          <leafValues>
            7.6503735780715942e-01 -2.1808207035064697e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 426 -1.9403386861085892e-02</internalNodes>
          <leafValues>
            -2.4962310492992401e-01 6.3336439430713654e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 427 4.1452981531620026e-02</internalNodes>
          <leafValues>
            2.4486558511853218e-02 -6.1238008737564087e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 428 -2.0580159500241280e-02</internalNodes>
          <leafValues>
            -4.2482832074165344e-01 3.4100335091352463e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 429 -2.7989696245640516e-03</internalNodes>
          <leafValues>
            1.2591117620468140e-01 -1.2575294077396393e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 430 -5.4488949477672577e-02</internalNodes>
          <leafValues>
            -5.3476321697235107e-01 2.8720479458570480e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 431 4.7989372164011002e-02</internalNodes>
          <leafValues>
            -5.2077107131481171e-02 3.0895870923995972e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 432 -2.5194657500833273e-03</internalNodes>
          <leafValues>
            1.0732188075780869e-01 -1.4146237075328827e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 433 1.2375768274068832e-02</internalNodes>
          <leafValues>
            -4.1419018059968948e-02 3.3591324090957642e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 434 2.2362180054187775e-02</internalNodes>
          <leafValues>
            4.4180735945701599e-02 -3.2126379013061523e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 435 -5.3207650780677795e-03</internalNodes>
          <leafValues>
            -3.6363291740417480e-01 3.7889257073402405e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 436 -6.1908692121505737e-02</internalNodes>
          <leafValues>
            -7.3577052354812622e-01 1.7005419358611107e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 437 -1.2901619076728821e-02</internalNodes>
          <leafValues>
            3.3785367012023926e-01 -4.4871211051940918e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 438 -5.5470615625381470e-03</internalNodes>
          <leafValues>
            2.1944484114646912e-01 -5.9688910841941833e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 439 -1.0904206428676844e-03</internalNodes>
          <leafValues>
            8.6313769221305847e-02 -1.5065406262874603e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 440 -1.4459725469350815e-02</internalNodes>
          <leafValues>
            -2.4838124215602875e-01 5.4135147482156754e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 441 -4.3811085633933544e-03</internalNodes>
          <leafValues>
            1.6397337615489960e-01 -8.6786322295665741e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 442 1.6131274402141571e-01</internalNodes>
          <leafValues>
            -4.9453686922788620e-02 2.6514932513237000e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 443 -4.7043688595294952e-02</internalNodes>
          <leafValues>
            2.0240071415901184e-01 -8.2790717482566833e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 444 8.3436127752065659e-03</internalNodes>
          <leafValues>
            -8.1715933978557587e-02 1.7768716812133789e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 445 1.5176631277427077e-03</internalNodes>
          <leafValues>
            -1.3330601155757904e-01 1.4637228846549988e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 446 1.2885455042123795e-02</internalNodes>
          <leafValues>
            -4.4028889387845993e-02 2.9843223094940186e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 447 -1.1426934041082859e-02</internalNodes>
          <leafValues>
            -7.0224881172180176e-01 1.9002066925168037e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 448 5.0574548542499542e-02</internalNodes>
          <leafValues>
            2.6794455945491791e-02 -3.9411392807960510e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 449 3.3058375120162964e-01</internalNodes>
          <leafValues>
            -4.6686217188835144e-02 2.5797381997108459e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 450 1.4257155358791351e-02</internalNodes>
          <leafValues>
            -7.6306328177452087e-02 1.5577408671379089e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 451 -1.5428602695465088e-02</internalNodes>
          <leafValues>
            2.2670020163059235e-01 -6.6598013043403625e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 452 -2.1748878061771393e-03</internalNodes>
          <leafValues>
            -2.4570636451244354e-01 4.8612467944622040e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 453 6.7450113594532013e-02</internalNodes>
          <leafValues>
            -2.5087513029575348e-02 4.7911429405212402e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 454 1.2745173880830407e-03</internalNodes>
          <leafValues>
            7.7236317098140717e-02 -1.6781747341156006e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 455 -4.3749026954174042e-02</internalNodes>
          <leafValues>
            -4.7647044062614441e-01 2.5721775367856026e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 456 1.1226964183151722e-02</internalNodes>
          <leafValues>
            -7.3909699916839600e-02 1.7550364136695862e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 457 2.4500388652086258e-02</internalNodes>
          <leafValues>
            -8.0063723027706146e-02 1.6842699050903320e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 458 -2.1734610199928284e-02</internalNodes>
          <leafValues>
            1.2746328115463257e-01 -1.2636770308017731e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 459 -6.3106184825301170e-04</internalNodes>
          <leafValues>
            1.3294377923011780e-01 -8.9823402464389801e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 460 -5.7849511504173279e-02</internalNodes>
          <leafValues>
            -7.7395695447921753e-01 1.5894401818513870e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 461 -1.3190675526857376e-02</internalNodes>
          <leafValues>
            -2.6213046908378601e-01 3.8724485784769058e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 462 1.0387315414845943e-02</internalNodes>
          <leafValues>
            -2.9638534411787987e-02 4.0217158198356628e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 463 -2.7859590481966734e-03</internalNodes>
          <leafValues>
            1.9803686439990997e-01 -5.4840914905071259e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 464 4.7718617133796215e-03</internalNodes>
          <leafValues>
            -5.9913862496614456e-02 1.8927276134490967e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 465 1.0098348371684551e-02</internalNodes>
          <leafValues>
            2.7784924954175949e-02 -4.4091022014617920e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 466 -3.6628376692533493e-03</internalNodes>
          <leafValues>
            -1.6440957784652710e-01 6.6691175103187561e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 467 -2.9355492442846298e-03</internalNodes>
          <leafValues>
            1.6801416873931885e-01 -6.4276203513145447e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 468 9.8745636641979218e-03</internalNodes>
          <leafValues>
            -6.7569710314273834e-02 1.7231388390064240e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 469 -2.7326144278049469e-02</internalNodes>
          <leafValues>
            1.6722387075424194e-01 -7.1019470691680908e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 470 3.1672210898250341e-03</internalNodes>
          <leafValues>
            -8.3880148828029633e-02 1.4424490928649902e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.3300720453262329e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 471 9.0567819774150848e-02</internalNodes>
          <leafValues>
            -1.3493633270263672e-01 5.4088944196701050e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 472 -7.8945467248558998e-04</internalNodes>
          <leafValues>
            1.3255538046360016e-01 -3.6932155489921570e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 473 -6.5115010738372803e-01</internalNodes>
          <leafValues>
            7.5212317705154419e-01 -4.6920977532863617e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 474 1.7242777347564697e-01</internalNodes>
          <leafValues>
            -8.5871018469333649e-02 3.7639421224594116e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 475 4.0629791328683496e-05</internalNodes>
          <leafValues>
            -3.3974730968475342e-01 9.2653572559356689e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 476 1.6646632924675941e-02</internalNodes>
          <leafValues>
            -1.6791792213916779e-01 1.2926384806632996e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 477 9.4026356935501099e-02</internalNodes>
          <leafValues>
            -7.3011301457881927e-02 3.7543204426765442e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 478 5.7243067771196365e-02</internalNodes>
          <leafValues>
            -6.1314594000577927e-02 3.4186851978302002e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 479 -2.0002605393528938e-02</internalNodes>
          <leafValues>
            -4.2167747020721436e-01 5.1411192864179611e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 480 2.3978028446435928e-02</internalNodes>
          <leafValues>
            6.4544364809989929e-02 -3.2811149954795837e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 481 -1.2600172776728868e-03</internalNodes>
          <leafValues>
            1.1007526516914368e-01 -1.9634690880775452e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 482 -1.9865188747644424e-02</internalNodes>
          <leafValues>
            1.9617734849452972e-01 -9.1448612511157990e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 483 -1.7699993913993239e-03</internalNodes>
          <leafValues>
            1.2055425345897675e-01 -2.0179896056652069e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 484 -1.3991612941026688e-02</internalNodes>
          <leafValues>
            -4.3008413910865784e-01 4.9876552075147629e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 485 1.3409096002578735e-01</internalNodes>
          <leafValues>
            -8.1784375011920929e-02 2.2542384266853333e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 486 4.4239312410354614e-03</internalNodes>
          <leafValues>
            -1.1621541529893875e-01 1.4856819808483124e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 487 1.0766070336103439e-02</internalNodes>
          <leafValues>
            -4.8474293202161789e-02 4.1895568370819092e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 488 -2.1557070314884186e-02</internalNodes>
          <leafValues>
            1.6107410192489624e-01 -1.2051305174827576e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 489 -6.1490274965763092e-02</internalNodes>
          <leafValues>
            -5.8222490549087524e-01 2.8985094279050827e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 490 -5.0031132996082306e-02</internalNodes>
          <leafValues>
            -8.1271141767501831e-01 1.5676697716116905e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 491 2.0089518278837204e-02</internalNodes>
          <leafValues>
            -5.9019487351179123e-02 2.7537846565246582e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 492 1.4110593125224113e-02</internalNodes>
          <leafValues>
            -4.2810078710317612e-02 3.3859074115753174e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 493 -7.0563019253313541e-03</internalNodes>
          <leafValues>
            -3.6335933208465576e-01 4.1905216872692108e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 494 1.2840154580771923e-02</internalNodes>
          <leafValues>
            -4.0174968540668488e-02 3.8658943772315979e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 495 7.3583322763442993e-01</internalNodes>
          <leafValues>
            -2.0969089120626450e-02 6.4347863197326660e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 496 6.7012771964073181e-02</internalNodes>
          <leafValues>
            2.1274680271744728e-02 -7.3925185203552246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 497 -1.3969019055366516e-01</internalNodes>
          <leafValues>
            -6.7940455675125122e-01 1.7100794240832329e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 498 -5.1006514579057693e-02</internalNodes>
          <leafValues>
            -6.2737327814102173e-01 1.8726838752627373e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 491 -3.6451430059969425e-03</internalNodes>
          <leafValues>
            1.6674229502677917e-01 -9.3456171452999115e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 499 -2.7525972574949265e-02</internalNodes>
          <leafValues>
            -4.2236119508743286e-01 3.3763200044631958e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 500 1.0835425928235054e-02</internalNodes>
          <leafValues>
            -5.0487104803323746e-02 2.8732225298881531e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 501 -2.0619914866983891e-03</internalNodes>
          <leafValues>
            1.1147275567054749e-01 -1.2988202273845673e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 502 -1.4811133965849876e-02</internalNodes>
          <leafValues>
            2.5142920017242432e-01 -6.7143760621547699e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 503 -8.8402088731527328e-03</internalNodes>
          <leafValues>
            -2.8946128487586975e-01 4.4859629124403000e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 504 1.8968723714351654e-02</internalNodes>
          <leafValues>
            -7.7729798853397369e-02 1.7808416485786438e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 505 -5.3596835583448410e-02</internalNodes>
          <leafValues>
            1.7275255918502808e-01 -1.0125810652971268e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 506 1.2512223795056343e-02</internalNodes>
          <leafValues>
            -6.4120963215827942e-02 1.9867907464504242e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 507 -7.9130977392196655e-03</internalNodes>
          <leafValues>
            1.7272327840328217e-01 -8.4821455180644989e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 508 1.5464982017874718e-02</internalNodes>
          <leafValues>
            3.5542614758014679e-02 -3.9564165472984314e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 509 -6.3752243295311928e-03</internalNodes>
          <leafValues>
            1.6229704022407532e-01 -8.7983518838882446e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 510 -6.3046552240848541e-03</internalNodes>
          <leafValues>
            1.0100087523460388e-01 -1.4115133881568909e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 383 6.1745904386043549e-02</internalNodes>
          <leafValues>
            -2.9666278511285782e-02 4.6413579583168030e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 511 5.7151276618242264e-02</internalNodes>
          <leafValues>
            1.6770651564002037e-02 -8.5719263553619385e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 512 -1.7707969993352890e-02</internalNodes>
          <leafValues>
            1.0798377543687820e-01 -1.1868039518594742e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 513 1.6361664980649948e-02</internalNodes>
          <leafValues>
            -3.9552256464958191e-02 3.1911152601242065e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 514 5.3081452846527100e-02</internalNodes>
          <leafValues>
            -2.5179054588079453e-02 5.0592291355133057e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 515 7.4595240876078606e-03</internalNodes>
          <leafValues>
            3.1585391610860825e-02 -4.0521115064620972e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 516 1.2646736577153206e-02</internalNodes>
          <leafValues>
            -3.0004229396581650e-02 4.1112685203552246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 517 -2.7177054435014725e-03</internalNodes>
          <leafValues>
            9.1065123677253723e-02 -1.2727026641368866e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 518 -2.4745635688304901e-02</internalNodes>
          <leafValues>
            1.6835735738277435e-01 -7.0476986467838287e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 519 1.5261542052030563e-02</internalNodes>
          <leafValues>
            -7.6660439372062683e-02 1.8895930051803589e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 520 5.2530366927385330e-02</internalNodes>
          <leafValues>
            1.7580827698111534e-02 -7.0493948459625244e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 521 -1.3845803914591670e-03</internalNodes>
          <leafValues>
            1.1797636747360229e-01 -1.0335523635149002e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 522 5.2573629654943943e-03</internalNodes>
          <leafValues>
            1.7169471830129623e-02 -6.8746191263198853e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 523 -3.8034975528717041e-02</internalNodes>
          <leafValues>
            -2.5136572122573853e-01 4.4204015284776688e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 524 -3.0414730310440063e-02</internalNodes>
          <leafValues>
            1.7500807344913483e-01 -6.2704391777515411e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 525 7.9452805221080780e-03</internalNodes>
          <leafValues>
            -8.8296391069889069e-02 1.3466779887676239e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 526 -9.4976648688316345e-03</internalNodes>
          <leafValues>
            4.1144633293151855e-01 -3.1605221331119537e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 527 1.8831409513950348e-02</internalNodes>
          <leafValues>
            1.8369853496551514e-02 -6.8457996845245361e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 528 3.7556543247774243e-04</internalNodes>
          <leafValues>
            -9.3435816466808319e-02 1.1936014145612717e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.1300904750823975e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 529 8.3184495568275452e-02</internalNodes>
          <leafValues>
            -1.9142901897430420e-01 4.6819770336151123e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 530 4.5986443758010864e-01</internalNodes>
          <leafValues>
            -6.1938252300024033e-02 4.4854798913002014e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 -7.0113623142242432e-01</internalNodes>
          <leafValues>
            6.6964197158813477e-01 -3.9543386548757553e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 531 -5.8101443573832512e-03</internalNodes>
          <leafValues>
            1.2973417341709137e-01 -2.5895270705223083e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 532 7.5866831466555595e-03</internalNodes>
          <leafValues>
            6.6238038241863251e-02 -2.8540530800819397e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 533 -1.7416808009147644e-01</internalNodes>
          <leafValues>
            -4.5569011569023132e-01 4.3042208999395370e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 534 -1.4352213591337204e-02</internalNodes>
          <leafValues>
            2.2671104967594147e-01 -8.6334697902202606e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 535 1.8142452836036682e-01</internalNodes>
          <leafValues>
            -5.8468498289585114e-02 3.1740799546241760e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 536 -2.1325027570128441e-02</internalNodes>
          <leafValues>
            2.5112453103065491e-01 -9.4144284725189209e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 537 4.5190732926130295e-02</internalNodes>
          <leafValues>
            -4.6274043619632721e-02 4.7674641013145447e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 538 6.4940485171973705e-03</internalNodes>
          <leafValues>
            -1.6045661270618439e-01 1.4620551466941833e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 539 -3.9245136082172394e-02</internalNodes>
          <leafValues>
            1.8089880049228668e-01 -1.0952411592006683e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 540 -1.5802736161276698e-03</internalNodes>
          <leafValues>
            1.1539659649133682e-01 -1.4668652415275574e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 541 -5.6231170892715454e-03</internalNodes>
          <leafValues>
            -3.9131468534469604e-01 3.9676561951637268e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 542 -1.3770518824458122e-02</internalNodes>
          <leafValues>
            3.6981076002120972e-01 -4.5446984469890594e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 543 -1.6078714281320572e-02</internalNodes>
          <leafValues>
            2.7879965305328369e-01 -5.6182362139225006e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 544 2.0131796598434448e-02</internalNodes>
          <leafValues>
            -6.8944565951824188e-02 2.1754765510559082e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 545 -3.1245704740285873e-02</internalNodes>
          <leafValues>
            2.2575758397579193e-01 -7.4308916926383972e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 546 1.0245067067444324e-02</internalNodes>
          <leafValues>
            -7.2076581418514252e-02 2.2349028289318085e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 547 1.1954498477280140e-02</internalNodes>
          <leafValues>
            4.3752361088991165e-02 -3.5348525643348694e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 548 7.5576074421405792e-02</internalNodes>
          <leafValues>
            -6.2353625893592834e-02 2.2906248271465302e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 549 -7.1830949746072292e-03</internalNodes>
          <leafValues>
            1.9126109778881073e-01 -8.1487253308296204e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 550 -4.1988561861217022e-03</internalNodes>
          <leafValues>
            1.0117536783218384e-01 -1.5153001248836517e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 551 4.1118156164884567e-02</internalNodes>
          <leafValues>
            -5.8386020362377167e-02 3.2954403758049011e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 552 1.5760356560349464e-02</internalNodes>
          <leafValues>
            -6.2615260481834412e-02 2.2541905939579010e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 553 -9.0054254978895187e-03</internalNodes>
          <leafValues>
            -3.6835294961929321e-01 4.1210174560546875e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 554 1.7856661230325699e-02</internalNodes>
          <leafValues>
            3.6064460873603821e-02 -4.0894255042076111e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 555 1.2603456154465675e-02</internalNodes>
          <leafValues>
            -8.1186659634113312e-02 1.6090020537376404e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 556 -3.5614324733614922e-03</internalNodes>
          <leafValues>
            7.8499227762222290e-02 -1.6367195546627045e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 556 -3.0394660308957100e-02</internalNodes>
          <leafValues>
            -5.8327299356460571e-01 2.5001650676131248e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 532 -1.9858428277075291e-03</internalNodes>
          <leafValues>
            -1.5499301254749298e-01 8.2601904869079590e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 557 -4.1235601529479027e-03</internalNodes>
          <leafValues>
            1.7151521146297455e-01 -7.4231117963790894e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 558 4.9531934782862663e-03</internalNodes>
          <leafValues>
            -6.9686815142631531e-02 1.7469523847103119e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 559 2.5912296026945114e-02</internalNodes>
          <leafValues>
            2.0956367254257202e-02 -5.8957982063293457e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 560 -6.2251374125480652e-02</internalNodes>
          <leafValues>
            -6.9199621677398682e-01 1.4746566303074360e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 561 -1.1896321550011635e-02</internalNodes>
          <leafValues>
            1.0142009705305099e-01 -1.1298549920320511e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 562 -8.9198127388954163e-03</internalNodes>
          <leafValues>
            -2.7546015381813049e-01 5.5319525301456451e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 563 -1.1121759191155434e-02</internalNodes>
          <leafValues>
            2.7344995737075806e-01 -4.3593466281890869e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 564 3.8282372988760471e-03</internalNodes>
          <leafValues>
            2.3613277822732925e-02 -5.0180220603942871e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 565 7.7560124918818474e-03</internalNodes>
          <leafValues>
            -5.8820262551307678e-02 1.9917018711566925e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 566 -2.3062979802489281e-02</internalNodes>
          <leafValues>
            -4.0237435698509216e-01 3.1486101448535919e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 567 9.6398487687110901e-02</internalNodes>
          <leafValues>
            -2.8232078999280930e-02 4.9855786561965942e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 568 5.0933817401528358e-03</internalNodes>
          <leafValues>
            -5.6809332221746445e-02 2.1341206133365631e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 569 8.9808449149131775e-02</internalNodes>
          <leafValues>
            -5.6101258844137192e-02 2.2318543493747711e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 570 -8.6826249025762081e-04</internalNodes>
          <leafValues>
            1.5154121816158295e-01 -8.7836518883705139e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 571 3.8973309099674225e-02</internalNodes>
          <leafValues>
            -4.9837119877338409e-02 2.5484260916709900e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 1.3346840441226959e-01</internalNodes>
          <leafValues>
            -5.9683289378881454e-02 2.4982361495494843e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 572 3.0731964856386185e-02</internalNodes>
          <leafValues>
            2.4506773799657822e-02 -5.0721120834350586e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 573 2.2302726283669472e-03</internalNodes>
          <leafValues>
            -1.0847946256399155e-01 1.0455220192670822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 551 -1.0135158896446228e-01</internalNodes>
          <leafValues>
            -4.2710167169570923e-01 2.6972638443112373e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 574 -1.6418520361185074e-02</internalNodes>
          <leafValues>
            3.9542868733406067e-01 -2.8637446463108063e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 575 -2.0957007072865963e-03</internalNodes>
          <leafValues>
            -5.2653133869171143e-01 2.1123684942722321e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 576 -4.0965871885418892e-03</internalNodes>
          <leafValues>
            7.8813403844833374e-02 -1.3653925061225891e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 577 -1.0355670005083084e-02</internalNodes>
          <leafValues>
            1.3514567911624908e-01 -9.5634266734123230e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 578 5.1560916006565094e-02</internalNodes>
          <leafValues>
            -6.4375840127468109e-02 1.9277527928352356e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 579 -4.9030669033527374e-03</internalNodes>
          <leafValues>
            1.5585561096668243e-01 -7.6984360814094543e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 580 1.4360308647155762e-02</internalNodes>
          <leafValues>
            -9.8129540681838989e-02 1.1893848329782486e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 581 -9.1609144583344460e-03</internalNodes>
          <leafValues>
            -4.0773552656173706e-01 2.7479087933897972e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 582 4.9157943576574326e-03</internalNodes>
          <leafValues>
            7.5988255441188812e-02 -1.4451086521148682e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 583 3.0453454237431288e-03</internalNodes>
          <leafValues>
            -7.6717287302017212e-02 1.6889402270317078e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.3188278675079346e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 584 8.3047643303871155e-02</internalNodes>
          <leafValues>
            -1.7870299518108368e-01 3.7217167019844055e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 585 2.0458400831557810e-04</internalNodes>
          <leafValues>
            1.1321008950471878e-01 -3.7649598717689514e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 586 2.6497101783752441e-01</internalNodes>
          <leafValues>
            -7.9360388219356537e-02 3.7658020853996277e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 587 1.3335217954590917e-03</internalNodes>
          <leafValues>
            -2.7655112743377686e-01 9.8676614463329315e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 588 -7.1045875549316406e-01</internalNodes>
          <leafValues>
            7.6266974210739136e-01 -3.3819604665040970e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 589 -6.3740842044353485e-02</internalNodes>
          <leafValues>
            -5.1584571599960327e-01 5.1781903952360153e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 590 -1.4266096055507660e-02</internalNodes>
          <leafValues>
            2.3088251054286957e-01 -1.0382619500160217e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 591 -6.0049234889447689e-03</internalNodes>
          <leafValues>
            1.2712681293487549e-01 -1.7800796031951904e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 592 -2.4325951933860779e-02</internalNodes>
          <leafValues>
            1.9610926508903503e-01 -1.1609581112861633e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 593 3.9798769354820251e-01</internalNodes>
          <leafValues>
            -4.2292471975088120e-02 4.8492801189422607e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 594 5.8809451758861542e-02</internalNodes>
          <leafValues>
            5.4057411849498749e-02 -3.3820435404777527e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 595 1.1973465007031336e-05</internalNodes>
          <leafValues>
            7.7803499996662140e-02 -2.1874263882637024e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 596 3.8181200623512268e-02</internalNodes>
          <leafValues>
            4.7759190201759338e-02 -3.7647888064384460e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 597 7.4832700192928314e-03</internalNodes>
          <leafValues>
            -7.0714868605136871e-02 2.6208674907684326e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 598 2.6426799595355988e-02</internalNodes>
          <leafValues>
            -5.2586950361728668e-02 3.0662426352500916e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 599 1.0650590993463993e-02</internalNodes>
          <leafValues>
            -1.1615359038114548e-01 1.8164968490600586e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 600 4.9375467933714390e-03</internalNodes>
          <leafValues>
            -4.4037383049726486e-02 3.7358787655830383e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 601 -1.1786422692239285e-02</internalNodes>
          <leafValues>
            1.9754615426063538e-01 -7.0466183125972748e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 602 -1.7021710518747568e-03</internalNodes>
          <leafValues>
            9.1228395700454712e-02 -1.6891007125377655e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 603 -1.0977969504892826e-02</internalNodes>
          <leafValues>
            3.1303271651268005e-01 -4.5982062816619873e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 604 -2.5059135630726814e-02</internalNodes>
          <leafValues>
            -4.4459149241447449e-01 3.2589308917522430e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 605 4.2148560285568237e-02</internalNodes>
          <leafValues>
            2.8811229392886162e-02 -4.3991643190383911e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 606 -2.2898275405168533e-02</internalNodes>
          <leafValues>
            1.8168684840202332e-01 -8.1678345799446106e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 607 7.7371289953589439e-03</internalNodes>
          <leafValues>
            -9.8269946873188019e-02 1.6661240160465240e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 608 -7.7651515603065491e-02</internalNodes>
          <leafValues>
            1.8720269203186035e-01 -8.3029851317405701e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 609 2.1680252626538277e-02</internalNodes>
          <leafValues>
            -7.6183512806892395e-02 2.3847225308418274e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 -2.8022448532283306e-03</internalNodes>
          <leafValues>
            1.0199382156133652e-01 -1.3549165427684784e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 610 1.8360907211899757e-02</internalNodes>
          <leafValues>
            -4.3740924447774887e-02 3.3225747942924500e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 611 -2.5943148881196976e-02</internalNodes>
          <leafValues>
            -2.7177163958549500e-01 5.2539858967065811e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 612 -5.7974043302237988e-03</internalNodes>
          <leafValues>
            1.8678964674472809e-01 -7.9402454197406769e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 613 6.4923800528049469e-02</internalNodes>
          <leafValues>
            -4.8576217144727707e-02 2.7050808072090149e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 614 -1.1508693546056747e-01</internalNodes>
          <leafValues>
            -7.1558028459548950e-01 2.0782833918929100e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 603 1.1082680895924568e-02</internalNodes>
          <leafValues>
            -4.3391283601522446e-02 3.0909100174903870e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 615 2.8053991496562958e-02</internalNodes>
          <leafValues>
            -6.9881312549114227e-02 1.8036033213138580e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 1.3163575902581215e-02</internalNodes>
          <leafValues>
            1.4824484288692474e-01 -8.9942276477813721e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 616 -1.2727284338325262e-03</internalNodes>
          <leafValues>
            1.0274786502122879e-01 -1.5658782422542572e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 617 9.7450174391269684e-02</internalNodes>
          <leafValues>
            1.6972545534372330e-02 -7.2909355163574219e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 618 1.9157465547323227e-02</internalNodes>
          <leafValues>
            7.6602920889854431e-02 -1.5731480717658997e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 619 -3.2292392849922180e-01</internalNodes>
          <leafValues>
            -7.2512549161911011e-01 1.6764415428042412e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 620 4.6151047945022583e-01</internalNodes>
          <leafValues>
            -4.3359450995922089e-02 3.1861051917076111e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 621 -9.0375803411006927e-03</internalNodes>
          <leafValues>
            1.1219201236963272e-01 -1.2923818826675415e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 622 1.5014317817986012e-02</internalNodes>
          <leafValues>
            -5.9894487261772156e-02 2.1256785094738007e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 623 -1.1647934094071388e-02</internalNodes>
          <leafValues>
            2.1931371092796326e-01 -5.5636916309595108e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 624 4.8586461693048477e-02</internalNodes>
          <leafValues>
            -1.3484746217727661e-01 1.0086496919393539e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 589 1.0626207292079926e-01</internalNodes>
          <leafValues>
            5.7796515524387360e-02 -2.4297113716602325e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 625 3.0158972367644310e-03</internalNodes>
          <leafValues>
            5.6869197636842728e-02 -2.0196637511253357e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 626 -3.3762049674987793e-01</internalNodes>
          <leafValues>
            -8.0722516775131226e-01 1.4060125686228275e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 627 1.2238564901053905e-02</internalNodes>
          <leafValues>
            3.2981991767883301e-02 -3.2982498407363892e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 628 -1.9345831125974655e-02</internalNodes>
          <leafValues>
            -3.5623386502265930e-01 2.9682748019695282e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 629 2.2637590765953064e-02</internalNodes>
          <leafValues>
            -5.4188717156648636e-02 2.1118828654289246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 630 7.7653257176280022e-03</internalNodes>
          <leafValues>
            3.6756690591573715e-02 -3.0629122257232666e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 631 -1.0857652872800827e-02</internalNodes>
          <leafValues>
            1.0317006707191467e-01 -1.0411162674427032e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 632 -1.4400638639926910e-02</internalNodes>
          <leafValues>
            2.0284149050712585e-01 -5.8639626950025558e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 633 -1.1516913771629333e-01</internalNodes>
          <leafValues>
            5.8850502967834473e-01 -1.7874846234917641e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 634 1.9307255744934082e-01</internalNodes>
          <leafValues>
            1.6513355076313019e-02 -6.8913781642913818e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 635 3.7262028455734253e-01</internalNodes>
          <leafValues>
            -3.9940413087606430e-02 3.1260868906974792e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 636 -2.7374053373932838e-02</internalNodes>
          <leafValues>
            -7.5413489341735840e-01 1.5137577429413795e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 637 1.8030285835266113e-02</internalNodes>
          <leafValues>
            -5.8262515813112259e-02 1.8924157321453094e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 638 -3.4585730172693729e-03</internalNodes>
          <leafValues>
            1.6272960603237152e-01 -6.5475031733512878e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 639 4.2677931487560272e-02</internalNodes>
          <leafValues>
            3.3825732767581940e-02 -3.2171031832695007e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.2051941156387329e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 640 6.5603092312812805e-02</internalNodes>
          <leafValues>
            -1.7030546069145203e-01 5.4328393936157227e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 641 2.3208864033222198e-01</internalNodes>
          <leafValues>
            -7.2425618767738342e-02 4.9403512477874756e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 642 1.6843761503696442e-01</internalNodes>
          <leafValues>
            -6.1532016843557358e-02 3.4683963656425476e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 643 -3.9282292127609253e-02</internalNodes>
          <leafValues>
            2.8084793686866760e-01 -9.4321556389331818e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 644 -4.8322845250368118e-03</internalNodes>
          <leafValues>
            1.3256664574146271e-01 -1.9832292199134827e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 -7.5070196390151978e-01</internalNodes>
          <leafValues>
            7.7934658527374268e-01 -2.6072407141327858e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 645 4.9696558713912964e-01</internalNodes>
          <leafValues>
            -2.6286447420716286e-02 5.8113634586334229e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 646 4.0268927812576294e-02</internalNodes>
          <leafValues>
            -1.3321495056152344e-01 1.3841487467288971e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 647 1.2760274112224579e-02</internalNodes>
          <leafValues>
            -8.8595688343048096e-02 2.3209527134895325e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 648 -5.7912711054086685e-03</internalNodes>
          <leafValues>
            2.2305113077163696e-01 -7.8261107206344604e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 649 -7.4930056929588318e-02</internalNodes>
          <leafValues>
            -3.4014865756034851e-01 4.6426184475421906e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 650 2.0805848762392998e-03</internalNodes>
          <leafValues>
            -1.2787991762161255e-01 1.3678950071334839e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 651 -2.8330001980066299e-02</internalNodes>
          <leafValues>
            -4.2113688588142395e-01 3.7141442298889160e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 652 1.2999758124351501e-01</internalNodes>
          <leafValues>
            -3.2073106616735458e-02 5.1814812421798706e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 653 -3.5731350071728230e-03</internalNodes>
          <leafValues>
            1.1209736019372940e-01 -1.6979917883872986e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 654 3.5233071446418762e-01</internalNodes>
          <leafValues>
            -3.3939693123102188e-02 5.4117071628570557e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 655 7.5718596577644348e-02</internalNodes>
          <leafValues>
            -6.1644591391086578e-02 2.5395926833152771e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 656 5.8987386524677277e-02</internalNodes>
          <leafValues>
            -6.3885457813739777e-02 2.7584266662597656e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 657 3.4291367977857590e-02</internalNodes>
          <leafValues>
            6.8722404539585114e-02 -2.0969323813915253e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 658 -7.6347542926669121e-04</internalNodes>
          <leafValues>
            8.2370065152645111e-02 -1.7361618578433990e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 659 1.1468805372714996e-02</internalNodes>
          <leafValues>
            -3.5659138113260269e-02 3.6462274193763733e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 660 1.1439383029937744e-01</internalNodes>
          <leafValues>
            -5.4914727807044983e-02 2.4447171390056610e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 661 -1.0560300201177597e-02</internalNodes>
          <leafValues>
            1.9897134602069855e-01 -8.4377571940422058e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 662 -4.7213781625032425e-02</internalNodes>
          <leafValues>
            -4.3475797772407532e-01 3.4757345914840698e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 -1.1453373357653618e-02</internalNodes>
          <leafValues>
            2.1982912719249725e-01 -8.5006915032863617e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 663 4.6229939471231773e-05</internalNodes>
          <leafValues>
            -2.4634802341461182e-01 6.3791289925575256e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 664 4.0496396832168102e-03</internalNodes>
          <leafValues>
            4.1049584746360779e-02 -3.4205344319343567e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 665 -2.6236455887556076e-03</internalNodes>
          <leafValues>
            2.0203779637813568e-01 -6.8772740662097931e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 666 -1.4804317057132721e-01</internalNodes>
          <leafValues>
            1.5481995046138763e-01 -7.4195422232151031e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 667 2.6829738169908524e-02</internalNodes>
          <leafValues>
            -6.2996879220008850e-02 2.5573539733886719e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 668 4.4678281992673874e-03</internalNodes>
          <leafValues>
            1.2465036660432816e-01 -1.0554395616054535e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 669 -1.8821496050804853e-03</internalNodes>
          <leafValues>
            1.1418550461530685e-01 -1.3306096196174622e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 670 -5.2235485054552555e-03</internalNodes>
          <leafValues>
            1.8190039694309235e-01 -7.6594091951847076e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 671 -2.9281523078680038e-02</internalNodes>
          <leafValues>
            1.6034163534641266e-01 -7.5094819068908691e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 672 -8.6434800177812576e-03</internalNodes>
          <leafValues>
            1.7939469218254089e-01 -6.9027394056320190e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 673 3.8960194587707520e-01</internalNodes>
          <leafValues>
            -2.3740721866488457e-02 5.8042585849761963e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 674 -5.9478762559592724e-03</internalNodes>
          <leafValues>
            2.3471400141716003e-01 -5.5241446942090988e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 675 -3.9934013038873672e-03</internalNodes>
          <leafValues>
            3.1079497933387756e-01 -3.7733271718025208e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 676 2.4308096617460251e-02</internalNodes>
          <leafValues>
            -1.0371243208646774e-01 1.1930453032255173e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 677 -1.0647097602486610e-02</internalNodes>
          <leafValues>
            -4.2811986804008484e-01 2.7656465768814087e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 678 4.7679569572210312e-02</internalNodes>
          <leafValues>
            1.6414180397987366e-02 -6.2806570529937744e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 679 2.4223295040428638e-03</internalNodes>
          <leafValues>
            -5.2839320152997971e-02 2.3429983854293823e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 543 -1.3072789646685123e-02</internalNodes>
          <leafValues>
            2.0458130538463593e-01 -5.6784112006425858e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 680 1.3171297032386065e-03</internalNodes>
          <leafValues>
            1.1241566389799118e-01 -1.0426949709653854e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 681 -5.8417949825525284e-02</internalNodes>
          <leafValues>
            -9.6162551641464233e-01 1.2371439486742020e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 682 -3.1243322155205533e-05</internalNodes>
          <leafValues>
            -2.0458802580833435e-01 5.1934890449047089e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 683 -2.7076696278527379e-04</internalNodes>
          <leafValues>
            1.5519177913665771e-01 -7.0527859032154083e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 684 2.7953948825597763e-02</internalNodes>
          <leafValues>
            2.0219424739480019e-02 -5.6238263845443726e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 685 3.7530042231082916e-02</internalNodes>
          <leafValues>
            -2.0228423178195953e-02 6.7683321237564087e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 686 1.7561557888984680e-01</internalNodes>
          <leafValues>
            -3.8349103182554245e-02 2.5545820593833923e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 687 3.7895265966653824e-02</internalNodes>
          <leafValues>
            -3.0167285352945328e-02 3.6471816897392273e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 688 -7.3985790368169546e-04</internalNodes>
          <leafValues>
            9.0812690556049347e-02 -1.4501437544822693e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 689 -4.9397712573409081e-03</internalNodes>
          <leafValues>
            3.0851370096206665e-01 -3.5585932433605194e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 690 -7.9768782597966492e-05</internalNodes>
          <leafValues>
            1.4360070228576660e-01 -6.9963298738002777e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 691 -2.4030812084674835e-02</internalNodes>
          <leafValues>
            -4.7328597307205200e-01 2.5795171037316322e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 692 -3.4754641354084015e-02</internalNodes>
          <leafValues>
            1.1296850442886353e-01 -9.3578062951564789e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 693 -1.3638816308230162e-03</internalNodes>
          <leafValues>
            1.4638391137123108e-01 -7.6941445469856262e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 694 -1.6096256673336029e-02</internalNodes>
          <leafValues>
            -3.9654040336608887e-01 2.5699300691485405e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 695 -2.2965774405747652e-03</internalNodes>
          <leafValues>
            1.5823929011821747e-01 -6.5377570688724518e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 696 1.4639707282185555e-02</internalNodes>
          <leafValues>
            -5.2192967385053635e-02 1.8104174733161926e-01</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          4 7 18 18 -1.</_>
        <_>
          4 16 18 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 14 25 -1.</_>
        <_>
          16 0 7 25 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 16 15 -1.</_>
        <_>
          10 10 8 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 15 18 -1.</_>
        <_>
          6 12 15 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 14 8 -1.</_>
        <_>
          13 15 7 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 23 14 2 -1.</_>
        <_>
          7 23 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 7 10 -1.</_>
        <_>
          9 8 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 21 18 -1.</_>
        <_>
          10 8 7 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 21 19 4 -1.</_>
        <_>
          6 23 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 24 5 -1.</_>
        <_>
          8 9 8 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 10 7 -1.</_>
        <_>
          12 12 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 8 10 16 -1.</_>
        <_>
          20 8 5 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 8 10 -1.</_>
        <_>
          9 20 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 6 18 -1.</_>
        <_>
          1 6 6 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 16 10 -1.</_>
        <_>
          8 7 16 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 10 2 -1.</_>
        <_>
          6 0 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 12 16 -1.</_>
        <_>
          11 2 6 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 18 20 4 -1.</_>
        <_>
          4 20 20 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 21 15 -1.</_>
        <_>
          0 15 21 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 3 12 -1.</_>
        <_>
          0 18 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 15 14 8 -1.</_>
        <_>
          3 19 14 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 16 21 -1.</_>
        <_>
          9 8 16 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 3 18 -1.</_>
        <_>
          6 10 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 9 9 -1.</_>
        <_>
          5 12 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 24 5 -1.</_>
        <_>
          9 1 8 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 15 7 -1.</_>
        <_>
          10 0 5 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 12 23 -1.</_>
        <_>
          8 2 4 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 20 4 -1.</_>
        <_>
          15 0 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 6 6 -1.</_>
        <_>
          20 1 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 12 12 -1.</_>
        <_>
          13 2 6 6 2.</_>
        <_>
          19 8 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 12 8 6 -1.</_>
        <_>
          21 12 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 4 20 -1.</_>
        <_>
          8 5 2 10 2.</_>
        <_>
          10 15 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 20 2 -1.</_>
        <_>
          1 8 10 1 2.</_>
        <_>
          11 9 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 18 4 3 -1.</_>
        <_>
          5 18 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 18 6 -1.</_>
        <_>
          12 13 9 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 19 11 6 -1.</_>
        <_>
          3 22 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 8 13 -1.</_>
        <_>
          13 9 4 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 8 10 -1.</_>
        <_>
          5 19 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 4 20 -1.</_>
        <_>
          0 5 2 10 2.</_>
        <_>
          2 15 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 18 2 -1.</_>
        <_>
          3 8 9 1 2.</_>
        <_>
          12 9 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 7 8 4 -1.</_>
        <_>
          13 9 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 21 12 -1.</_>
        <_>
          9 9 7 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 24 21 -1.</_>
        <_>
          9 3 8 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 8 10 -1.</_>
        <_>
          4 5 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 9 8 -1.</_>
        <_>
          4 16 3 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 13 17 12 -1.</_>
        <_>
          1 17 17 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 18 2 -1.</_>
        <_>
          7 10 9 1 2.</_>
        <_>
          16 11 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 20 15 3 -1.</_>
        <_>
          9 21 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 24 4 -1.</_>
        <_>
          0 10 12 2 2.</_>
        <_>
          12 12 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 6 4 -1.</_>
        <_>
          3 7 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 13 9 -1.</_>
        <_>
          5 3 13 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 9 1 -1.</_>
        <_>
          13 7 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 19 18 -1.</_>
        <_>
          3 13 19 6 3.</_></rects>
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
          16 7 6 17 -1.</_>
        <_>
          19 7 3 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 24 5 -1.</_>
        <_>
          12 19 12 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 15 5 3 -1.</_>
        <_>
          10 16 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 12 12 -1.</_>
        <_>
          14 14 4 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 12 15 -1.</_>
        <_>
          0 13 12 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 9 18 -1.</_>
        <_>
          7 15 9 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 12 8 -1.</_>
        <_>
          6 16 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 12 23 -1.</_>
        <_>
          14 1 6 23 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 12 10 -1.</_>
        <_>
          6 18 12 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 22 18 -1.</_>
        <_>
          1 11 22 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 12 12 -1.</_>
        <_>
          13 9 6 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 6 4 -1.</_>
        <_>
          21 0 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 13 8 -1.</_>
        <_>
          12 7 13 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 11 12 -1.</_>
        <_>
          6 7 11 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 18 9 6 -1.</_>
        <_>
          1 21 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 17 13 8 -1.</_>
        <_>
          3 21 13 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 8 12 -1.</_>
        <_>
          17 1 4 6 2.</_>
        <_>
          21 7 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 22 15 -1.</_>
        <_>
          1 14 22 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 8 14 -1.</_>
        <_>
          0 1 4 7 2.</_>
        <_>
          4 8 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 8 2 -1.</_>
        <_>
          7 0 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 13 15 -1.</_>
        <_>
          9 15 13 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 18 18 -1.</_>
        <_>
          7 7 18 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 11 8 -1.</_>
        <_>
          11 6 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 21 6 4 -1.</_>
        <_>
          8 23 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 24 3 -1.</_>
        <_>
          8 10 8 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 17 12 -1.</_>
        <_>
          5 10 17 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 9 4 -1.</_>
        <_>
          3 8 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 17 6 6 -1.</_>
        <_>
          14 20 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 12 12 -1.</_>
        <_>
          4 11 4 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 19 15 6 -1.</_>
        <_>
          6 19 5 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 2 5 -1.</_>
        <_>
          2 8 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 14 9 -1.</_>
        <_>
          12 11 7 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 4 7 -1.</_>
        <_>
          4 0 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 10 6 -1.</_>
        <_>
          11 4 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 1 14 -1.</_>
        <_>
          8 7 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 20 18 -1.</_>
        <_>
          0 13 20 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 9 9 -1.</_>
        <_>
          14 14 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 15 6 -1.</_>
        <_>
          5 7 5 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 15 10 10 -1.</_>
        <_>
          20 15 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 11 6 5 -1.</_>
        <_>
          22 11 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 12 16 -1.</_>
        <_>
          10 7 4 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 9 3 -1.</_>
        <_>
          9 13 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 12 16 -1.</_>
        <_>
          8 2 4 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 24 24 -1.</_>
        <_>
          9 0 8 24 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 2 11 -1.</_>
        <_>
          3 2 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 22 9 3 -1.</_>
        <_>
          3 22 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 14 4 -1.</_>
        <_>
          7 17 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 19 4 -1.</_>
        <_>
          5 16 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 2 6 -1.</_>
        <_>
          0 22 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 3 12 -1.</_>
        <_>
          0 16 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 10 6 -1.</_>
        <_>
          4 13 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 13 18 -1.</_>
        <_>
          8 12 13 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 22 4 -1.</_>
        <_>
          1 2 11 2 2.</_>
        <_>
          12 4 11 2 2.</_></rects>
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
          5 17 10 6 -1.</_>
        <_>
          5 20 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 24 11 -1.</_>
        <_>
          13 14 12 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 10 14 -1.</_>
        <_>
          16 3 5 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 20 24 -1.</_>
        <_>
          5 1 10 12 2.</_>
        <_>
          15 13 10 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 15 11 -1.</_>
        <_>
          8 14 5 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 12 12 -1.</_>
        <_>
          3 4 12 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 22 23 3 -1.</_>
        <_>
          2 23 23 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 22 17 3 -1.</_>
        <_>
          4 23 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 8 2 2 -1.</_>
        <_>
          13 9 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 20 14 4 -1.</_>
        <_>
          3 22 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 19 11 6 -1.</_>
        <_>
          14 22 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 12 14 -1.</_>
        <_>
          7 15 12 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 22 16 2 -1.</_>
        <_>
          17 22 8 2 2.</_></rects>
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
          2 1 20 24 -1.</_>
        <_>
          2 9 20 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 14 13 -1.</_>
        <_>
          7 12 7 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 15 12 -1.</_>
        <_>
          6 19 15 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 19 20 6 -1.</_>
        <_>
          2 22 20 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 12 12 -1.</_>
        <_>
          9 17 12 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 21 8 -1.</_>
        <_>
          3 6 21 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 13 9 -1.</_>
        <_>
          5 8 13 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 17 16 -1.</_>
        <_>
          3 13 17 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 21 18 -1.</_>
        <_>
          7 7 7 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 12 19 -1.</_>
        <_>
          12 4 6 19 2.</_></rects>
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
          21 8 4 9 -1.</_>
        <_>
          23 8 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 21 6 -1.</_>
        <_>
          10 10 7 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 13 4 -1.</_>
        <_>
          8 10 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 9 9 -1.</_>
        <_>
          12 9 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 16 6 -1.</_>
        <_>
          0 8 8 3 2.</_>
        <_>
          8 11 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 8 14 -1.</_>
        <_>
          4 9 4 7 2.</_>
        <_>
          8 16 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 13 5 10 -1.</_>
        <_>
          16 18 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 17 9 6 -1.</_>
        <_>
          13 20 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 12 13 -1.</_>
        <_>
          11 8 4 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 2 14 -1.</_>
        <_>
          0 18 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 21 12 -1.</_>
        <_>
          0 17 21 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 19 6 6 -1.</_>
        <_>
          10 22 6 3 2.</_></rects>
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
          3 0 20 6 -1.</_>
        <_>
          3 3 20 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 10 9 -1.</_>
        <_>
          10 14 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 6 10 -1.</_>
        <_>
          7 14 3 5 2.</_>
        <_>
          10 19 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 6 14 -1.</_>
        <_>
          16 10 3 7 2.</_>
        <_>
          19 17 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 6 12 -1.</_>
        <_>
          0 2 3 6 2.</_>
        <_>
          3 8 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 19 15 -1.</_>
        <_>
          2 12 19 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 11 21 -1.</_>
        <_>
          13 11 11 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 5 8 -1.</_>
        <_>
          3 4 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 10 10 -1.</_>
        <_>
          9 10 5 5 2.</_>
        <_>
          14 15 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 16 2 -1.</_>
        <_>
          2 15 16 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 14 11 6 -1.</_>
        <_>
          14 17 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 21 15 4 -1.</_>
        <_>
          7 21 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 21 3 -1.</_>
        <_>
          10 2 7 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 3 2 9 -1.</_>
        <_>
          17 6 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 9 9 -1.</_>
        <_>
          10 15 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 23 18 -1.</_>
        <_>
          0 13 23 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 0 3 18 -1.</_>
        <_>
          21 6 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 8 1 -1.</_>
        <_>
          5 8 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 6 22 -1.</_>
        <_>
          10 1 2 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 12 8 -1.</_>
        <_>
          1 4 6 4 2.</_>
        <_>
          7 8 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 8 18 -1.</_>
        <_>
          0 0 4 9 2.</_>
        <_>
          4 9 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 15 9 -1.</_>
        <_>
          9 12 15 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 8 14 -1.</_>
        <_>
          10 11 4 7 2.</_>
        <_>
          14 18 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 9 15 -1.</_>
        <_>
          9 9 9 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 14 24 -1.</_>
        <_>
          4 8 14 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 16 8 6 -1.</_>
        <_>
          2 19 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 10 12 -1.</_>
        <_>
          14 6 10 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 18 3 -1.</_>
        <_>
          13 10 6 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 12 1 -1.</_>
        <_>
          16 1 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 14 10 -1.</_>
        <_>
          10 9 7 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 10 10 -1.</_>
        <_>
          12 2 5 5 2.</_>
        <_>
          17 7 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 15 12 -1.</_>
        <_>
          6 15 15 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 24 6 -1.</_>
        <_>
          8 19 8 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 18 24 -1.</_>
        <_>
          4 9 18 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 18 15 -1.</_>
        <_>
          4 11 18 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 12 3 -1.</_>
        <_>
          17 0 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 22 25 -1.</_>
        <_>
          11 0 11 25 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 14 9 10 -1.</_>
        <_>
          15 19 9 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 19 16 6 -1.</_>
        <_>
          2 22 16 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 17 15 -1.</_>
        <_>
          3 15 17 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 11 15 -1.</_>
        <_>
          14 7 11 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 24 15 -1.</_>
        <_>
          9 8 8 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 8 9 -1.</_>
        <_>
          6 7 8 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 16 8 -1.</_>
        <_>
          0 19 16 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 20 18 5 -1.</_>
        <_>
          11 20 6 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 22 15 -1.</_>
        <_>
          2 15 22 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 17 20 8 -1.</_>
        <_>
          3 21 20 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 17 10 -1.</_>
        <_>
          2 5 17 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 10 12 -1.</_>
        <_>
          7 7 10 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 15 22 10 -1.</_>
        <_>
          14 15 11 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 18 15 -1.</_>
        <_>
          8 10 6 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 10 17 -1.</_>
        <_>
          6 3 5 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 6 16 -1.</_>
        <_>
          7 6 3 8 2.</_>
        <_>
          10 14 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 3 6 12 -1.</_>
        <_>
          19 3 3 6 2.</_>
        <_>
          22 9 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 24 9 -1.</_>
        <_>
          9 13 8 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 16 14 -1.</_>
        <_>
          2 11 8 7 2.</_>
        <_>
          10 18 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 18 2 -1.</_>
        <_>
          7 15 9 1 2.</_>
        <_>
          16 16 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 10 6 9 -1.</_>
        <_>
          17 10 3 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 9 16 -1.</_>
        <_>
          14 0 3 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 14 10 -1.</_>
        <_>
          11 2 7 5 2.</_>
        <_>
          18 7 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 7 18 -1.</_>
        <_>
          4 12 7 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 10 22 -1.</_>
        <_>
          17 1 5 22 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 9 8 5 -1.</_>
        <_>
          21 9 4 5 2.</_></rects>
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
          0 9 22 2 -1.</_>
        <_>
          0 9 11 1 2.</_>
        <_>
          11 10 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 10 15 -1.</_>
        <_>
          9 14 10 5 3.</_></rects>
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
          0 9 1 16 -1.</_>
        <_>
          0 17 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 19 21 -1.</_>
        <_>
          2 7 19 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 20 22 3 -1.</_>
        <_>
          2 21 22 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 12 12 -1.</_>
        <_>
          10 10 6 6 2.</_>
        <_>
          16 16 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 8 2 -1.</_>
        <_>
          4 12 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 6 13 -1.</_>
        <_>
          3 6 3 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 9 15 -1.</_>
        <_>
          9 3 3 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 13 2 -1.</_>
        <_>
          10 13 13 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 17 8 8 -1.</_>
        <_>
          4 17 4 4 2.</_>
        <_>
          8 21 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 21 12 -1.</_>
        <_>
          4 17 21 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 6 6 -1.</_>
        <_>
          0 22 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 2 2 -1.</_>
        <_>
          1 13 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 15 14 -1.</_>
        <_>
          4 18 15 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 15 12 -1.</_>
        <_>
          14 4 5 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 7 12 -1.</_>
        <_>
          10 4 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 6 4 -1.</_>
        <_>
          3 4 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 23 16 -1.</_>
        <_>
          2 12 23 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 16 2 -1.</_>
        <_>
          7 11 16 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 16 5 8 -1.</_>
        <_>
          16 20 5 4 2.</_></rects>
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
          2 7 14 12 -1.</_>
        <_>
          2 7 7 6 2.</_>
        <_>
          9 13 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 20 10 -1.</_>
        <_>
          0 7 10 5 2.</_>
        <_>
          10 12 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 20 6 -1.</_>
        <_>
          1 2 10 3 2.</_>
        <_>
          11 5 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 6 1 2 -1.</_>
        <_>
          20 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 13 16 -1.</_>
        <_>
          8 16 13 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 16 9 -1.</_>
        <_>
          17 15 8 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 21 18 -1.</_>
        <_>
          3 10 21 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 10 7 -1.</_>
        <_>
          5 18 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 14 11 -1.</_>
        <_>
          12 11 7 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 21 11 4 -1.</_>
        <_>
          12 23 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 14 15 -1.</_>
        <_>
          6 15 14 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 12 9 -1.</_>
        <_>
          9 3 4 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 18 12 -1.</_>
        <_>
          6 12 18 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 2 8 12 -1.</_>
        <_>
          17 2 4 6 2.</_>
        <_>
          21 8 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 15 8 -1.</_>
        <_>
          15 0 5 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 10 22 -1.</_>
        <_>
          11 0 5 22 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 1 18 -1.</_>
        <_>
          0 16 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 24 21 -1.</_>
        <_>
          9 7 8 7 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 14 6 -1.</_>
        <_>
          7 10 14 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 24 6 -1.</_>
        <_>
          0 3 24 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 13 11 12 -1.</_>
        <_>
          12 17 11 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 17 12 6 -1.</_>
        <_>
          13 20 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 22 12 -1.</_>
        <_>
          3 19 22 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 5 6 -1.</_>
        <_>
          5 10 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 19 6 2 -1.</_>
        <_>
          19 19 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 6 24 -1.</_>
        <_>
          16 1 2 24 3.</_></rects>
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
          9 0 14 1 -1.</_>
        <_>
          16 0 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 7 3 -1.</_>
        <_>
          6 15 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 20 18 4 -1.</_>
        <_>
          9 20 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 8 6 -1.</_>
        <_>
          3 4 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 8 16 -1.</_>
        <_>
          0 5 4 8 2.</_>
        <_>
          4 13 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 8 18 -1.</_>
        <_>
          0 6 4 9 2.</_>
        <_>
          4 15 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 20 15 -1.</_>
        <_>
          2 12 20 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 6 6 -1.</_>
        <_>
          5 18 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 18 3 -1.</_>
        <_>
          13 7 6 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 9 11 -1.</_>
        <_>
          8 1 3 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 8 3 4 -1.</_>
        <_>
          19 10 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 12 12 -1.</_>
        <_>
          5 12 6 6 2.</_>
        <_>
          11 18 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 24 6 1 -1.</_>
        <_>
          21 24 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 9 8 8 -1.</_>
        <_>
          17 9 4 4 2.</_>
        <_>
          21 13 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 2 6 -1.</_>
        <_>
          1 19 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 17 10 6 -1.</_>
        <_>
          2 20 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 15 12 -1.</_>
        <_>
          1 14 15 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 21 12 -1.</_>
        <_>
          8 9 7 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 13 8 -1.</_>
        <_>
          5 7 13 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 15 18 -1.</_>
        <_>
          0 7 15 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 13 6 -1.</_>
        <_>
          1 17 13 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 10 13 -1.</_>
        <_>
          9 0 5 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 12 1 -1.</_>
        <_>
          9 0 6 1 2.</_></rects>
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
          0 2 20 18 -1.</_>
        <_>
          10 2 10 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 16 4 -1.</_>
        <_>
          12 14 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 20 3 -1.</_>
        <_>
          2 4 20 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 14 9 -1.</_>
        <_>
          3 11 14 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 5 15 -1.</_>
        <_>
          2 10 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 4 12 -1.</_>
        <_>
          16 6 2 6 2.</_>
        <_>
          18 12 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 4 9 -1.</_>
        <_>
          9 14 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 14 12 -1.</_>
        <_>
          8 12 7 6 2.</_>
        <_>
          15 18 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 9 10 3 -1.</_>
        <_>
          14 10 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 6 11 -1.</_>
        <_>
          9 7 2 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 10 16 -1.</_>
        <_>
          5 15 10 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 20 12 5 -1.</_>
        <_>
          19 20 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 24 18 -1.</_>
        <_>
          9 10 8 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 8 14 -1.</_>
        <_>
          14 18 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 16 8 -1.</_>
        <_>
          6 21 16 4 2.</_></rects>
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
          3 14 10 11 -1.</_>
        <_>
          8 14 5 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 16 16 6 -1.</_>
        <_>
          12 16 8 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 11 12 -1.</_>
        <_>
          13 8 11 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 17 6 4 -1.</_>
        <_>
          14 19 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 19 15 -1.</_>
        <_>
          4 13 19 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 15 18 -1.</_>
        <_>
          6 10 15 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 4 7 -1.</_>
        <_>
          2 9 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 25 8 -1.</_>
        <_>
          0 4 25 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 17 12 -1.</_>
        <_>
          8 11 17 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 5 15 -1.</_>
        <_>
          16 12 5 5 3.</_></rects>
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
          1 19 15 4 -1.</_>
        <_>
          1 21 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 8 3 -1.</_>
        <_>
          15 13 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 12 13 -1.</_>
        <_>
          9 4 4 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 18 19 -1.</_>
        <_>
          11 1 6 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 16 6 -1.</_>
        <_>
          8 7 16 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 7 12 -1.</_>
        <_>
          2 6 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 8 3 -1.</_>
        <_>
          11 14 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 10 4 -1.</_>
        <_>
          19 2 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 8 16 -1.</_>
        <_>
          17 0 4 8 2.</_>
        <_>
          21 8 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 16 10 -1.</_>
        <_>
          0 5 8 5 2.</_>
        <_>
          8 10 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 8 5 -1.</_>
        <_>
          12 12 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 21 4 2 -1.</_>
        <_>
          20 21 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 9 9 -1.</_>
        <_>
          3 11 3 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 4 15 -1.</_>
        <_>
          8 12 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 9 6 12 -1.</_>
        <_>
          17 13 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 18 18 -1.</_>
        <_>
          2 4 9 9 2.</_>
        <_>
          11 13 9 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 16 4 -1.</_>
        <_>
          1 6 8 2 2.</_>
        <_>
          9 8 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 23 12 2 -1.</_>
        <_>
          4 23 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 13 6 8 -1.</_>
        <_>
          18 17 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 9 3 16 -1.</_>
        <_>
          20 17 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 14 10 3 -1.</_>
        <_>
          11 15 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 2 6 18 -1.</_>
        <_>
          17 2 2 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 12 2 -1.</_>
        <_>
          9 0 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 12 9 -1.</_>
        <_>
          13 18 12 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 20 6 1 -1.</_>
        <_>
          3 20 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 20 14 -1.</_>
        <_>
          12 4 10 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 16 16 -1.</_>
        <_>
          8 17 16 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 8 14 -1.</_>
        <_>
          16 10 4 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 16 23 -1.</_>
        <_>
          17 0 8 23 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 3 2 6 -1.</_>
        <_>
          19 3 1 3 2.</_>
        <_>
          20 6 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 5 15 -1.</_>
        <_>
          3 11 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 13 2 -1.</_>
        <_>
          0 9 13 1 2.</_></rects>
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
          6 5 12 19 -1.</_>
        <_>
          10 5 4 19 3.</_></rects>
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
          3 19 9 6 -1.</_>
        <_>
          3 22 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 23 12 -1.</_>
        <_>
          2 17 23 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 24 18 -1.</_>
        <_>
          8 8 8 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 7 6 7 -1.</_>
        <_>
          15 7 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 11 3 -1.</_>
        <_>
          1 11 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 20 2 -1.</_>
        <_>
          4 11 10 1 2.</_>
        <_>
          14 12 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 20 15 5 -1.</_>
        <_>
          6 20 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 5 16 -1.</_>
        <_>
          5 16 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 19 13 6 -1.</_>
        <_>
          11 22 13 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 19 15 -1.</_>
        <_>
          4 11 19 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 9 24 -1.</_>
        <_>
          10 9 9 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 14 13 -1.</_>
        <_>
          14 8 7 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 22 14 3 -1.</_>
        <_>
          8 22 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 16 5 6 -1.</_>
        <_>
          14 19 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 10 14 -1.</_>
        <_>
          3 18 10 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 18 12 -1.</_>
        <_>
          13 8 6 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 4 3 -1.</_>
        <_>
          11 13 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 2 8 1 -1.</_>
        <_>
          21 2 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 9 12 -1.</_>
        <_>
          11 17 9 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 18 18 -1.</_>
        <_>
          1 13 18 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 8 24 -1.</_>
        <_>
          8 0 4 12 2.</_>
        <_>
          12 12 4 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 15 3 10 -1.</_>
        <_>
          22 20 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 18 12 7 -1.</_>
        <_>
          17 18 4 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 4 3 -1.</_>
        <_>
          13 13 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 17 14 6 -1.</_>
        <_>
          4 20 14 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 16 12 -1.</_>
        <_>
          2 15 16 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 14 7 -1.</_>
        <_>
          14 5 7 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 8 14 -1.</_>
        <_>
          17 1 4 7 2.</_>
        <_>
          21 8 4 7 2.</_></rects>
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
          9 14 7 2 -1.</_>
        <_>
          9 15 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 17 6 4 -1.</_>
        <_>
          0 19 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 2 10 12 -1.</_>
        <_>
          15 2 5 6 2.</_>
        <_>
          20 8 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 22 1 -1.</_>
        <_>
          12 0 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 9 11 -1.</_>
        <_>
          14 11 3 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 5 6 -1.</_>
        <_>
          12 9 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 21 12 -1.</_>
        <_>
          2 4 21 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 18 2 -1.</_>
        <_>
          12 6 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 19 19 6 -1.</_>
        <_>
          1 22 19 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 12 1 -1.</_>
        <_>
          12 12 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 6 3 -1.</_>
        <_>
          9 11 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 18 4 7 -1.</_>
        <_>
          21 18 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 12 10 -1.</_>
        <_>
          3 11 6 5 2.</_>
        <_>
          9 16 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 10 3 -1.</_>
        <_>
          4 11 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 4 8 -1.</_>
        <_>
          1 5 2 4 2.</_>
        <_>
          3 9 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 20 1 -1.</_>
        <_>
          10 12 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 18 2 5 -1.</_>
        <_>
          3 18 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 3 6 -1.</_>
        <_>
          7 7 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 18 9 -1.</_>
        <_>
          9 7 6 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 15 17 -1.</_>
        <_>
          9 1 5 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 15 12 6 -1.</_>
        <_>
          4 17 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 18 8 -1.</_>
        <_>
          5 11 9 4 2.</_>
        <_>
          14 15 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 9 12 15 -1.</_>
        <_>
          17 14 4 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 13 15 -1.</_>
        <_>
          10 14 13 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 17 20 4 -1.</_>
        <_>
          4 19 20 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 6 8 -1.</_>
        <_>
          3 9 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 21 4 4 -1.</_>
        <_>
          0 23 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 4 6 -1.</_>
        <_>
          2 11 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 14 4 -1.</_>
        <_>
          12 10 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 8 12 -1.</_>
        <_>
          0 19 8 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 23 9 2 -1.</_>
        <_>
          19 23 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 16 21 -1.</_>
        <_>
          7 11 16 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 1 3 23 -1.</_>
        <_>
          21 1 1 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 4 6 -1.</_>
        <_>
          1 7 2 3 2.</_>
        <_>
          3 10 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 5 12 1 -1.</_>
        <_>
          15 5 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 20 12 -1.</_>
        <_>
          5 13 20 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 10 18 -1.</_>
        <_>
          10 16 10 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 19 19 6 -1.</_>
        <_>
          2 22 19 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 11 15 -1.</_>
        <_>
          12 11 11 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 6 12 -1.</_>
        <_>
          4 18 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 24 22 -1.</_>
        <_>
          9 2 8 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 24 18 1 -1.</_>
        <_>
          12 24 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 14 10 -1.</_>
        <_>
          13 15 7 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 8 15 -1.</_>
        <_>
          15 15 8 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 11 15 -1.</_>
        <_>
          8 15 11 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 13 6 -1.</_>
        <_>
          1 19 13 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 9 10 -1.</_>
        <_>
          14 8 9 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 5 12 -1.</_>
        <_>
          4 10 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 8 3 -1.</_>
        <_>
          7 12 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 8 6 -1.</_>
        <_>
          10 8 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 20 21 -1.</_>
        <_>
          2 8 20 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 4 1 20 -1.</_>
        <_>
          24 14 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 9 12 -1.</_>
        <_>
          13 10 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 8 9 -1.</_>
        <_>
          12 3 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 14 4 -1.</_>
        <_>
          0 17 14 2 2.</_></rects>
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
          12 13 7 12 -1.</_>
        <_>
          12 19 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 17 5 6 -1.</_>
        <_>
          13 20 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 8 3 -1.</_>
        <_>
          5 12 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 20 12 5 -1.</_>
        <_>
          11 20 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 22 12 1 -1.</_>
        <_>
          11 22 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 14 10 -1.</_>
        <_>
          9 11 7 5 2.</_>
        <_>
          16 16 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 9 3 -1.</_>
        <_>
          5 16 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 4 6 -1.</_>
        <_>
          1 3 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 20 12 1 -1.</_>
        <_>
          18 20 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 2 12 -1.</_>
        <_>
          0 16 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 12 12 -1.</_>
        <_>
          11 16 12 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 18 15 -1.</_>
        <_>
          2 13 18 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 19 12 -1.</_>
        <_>
          4 12 19 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 8 12 -1.</_>
        <_>
          0 3 4 6 2.</_>
        <_>
          4 9 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 8 1 -1.</_>
        <_>
          4 6 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 9 3 -1.</_>
        <_>
          4 7 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 18 6 2 -1.</_>
        <_>
          19 18 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 12 13 -1.</_>
        <_>
          12 0 4 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 21 15 -1.</_>
        <_>
          10 10 7 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 22 10 -1.</_>
        <_>
          3 5 11 5 2.</_>
        <_>
          14 10 11 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 18 8 -1.</_>
        <_>
          3 6 9 4 2.</_>
        <_>
          12 10 9 4 2.</_></rects>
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
          7 19 16 6 -1.</_>
        <_>
          7 22 16 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 18 1 -1.</_>
        <_>
          13 0 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 12 16 -1.</_>
        <_>
          6 8 6 8 2.</_>
        <_>
          12 16 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 10 12 -1.</_>
        <_>
          0 8 5 6 2.</_>
        <_>
          5 14 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 13 10 -1.</_>
        <_>
          8 6 13 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 10 18 -1.</_>
        <_>
          4 7 10 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 12 2 -1.</_>
        <_>
          3 12 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 16 6 -1.</_>
        <_>
          1 5 8 3 2.</_>
        <_>
          9 8 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 9 17 -1.</_>
        <_>
          13 0 3 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 1 4 8 -1.</_>
        <_>
          23 1 2 8 2.</_></rects>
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
          8 0 3 6 -1.</_>
        <_>
          8 3 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 1 1 10 -1.</_>
        <_>
          24 6 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 8 2 -1.</_>
        <_>
          16 14 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 20 2 -1.</_>
        <_>
          2 13 10 1 2.</_>
        <_>
          12 14 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 22 6 -1.</_>
        <_>
          2 11 11 3 2.</_>
        <_>
          13 14 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 20 18 -1.</_>
        <_>
          5 3 10 9 2.</_>
        <_>
          15 12 10 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 18 4 -1.</_>
        <_>
          5 8 9 2 2.</_>
        <_>
          14 10 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 15 10 -1.</_>
        <_>
          4 14 15 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 20 16 3 -1.</_>
        <_>
          17 20 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 17 24 -1.</_>
        <_>
          5 9 17 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 16 18 -1.</_>
        <_>
          6 10 16 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 22 10 3 -1.</_>
        <_>
          5 22 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 18 9 -1.</_>
        <_>
          9 0 6 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 16 12 -1.</_>
        <_>
          6 19 16 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 10 7 15 -1.</_>
        <_>
          18 15 7 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 12 5 -1.</_>
        <_>
          13 12 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 12 8 -1.</_>
        <_>
          12 14 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 21 7 4 -1.</_>
        <_>
          18 23 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 25 15 -1.</_>
        <_>
          0 15 25 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 18 17 4 -1.</_>
        <_>
          8 20 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 1 14 -1.</_>
        <_>
          0 18 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 23 15 -1.</_>
        <_>
          2 12 23 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 6 9 -1.</_>
        <_>
          12 3 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 5 5 4 -1.</_>
        <_>
          12 7 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 17 18 -1.</_>
        <_>
          8 11 17 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 12 24 -1.</_>
        <_>
          5 0 6 12 2.</_>
        <_>
          11 12 6 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 12 10 -1.</_>
        <_>
          10 14 6 5 2.</_>
        <_>
          16 19 6 5 2.</_></rects>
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
          11 12 10 3 -1.</_>
        <_>
          11 13 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 21 6 3 -1.</_>
        <_>
          2 21 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 13 7 3 -1.</_>
        <_>
          18 14 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 24 18 -1.</_>
        <_>
          9 12 8 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 9 18 -1.</_>
        <_>
          8 0 3 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 0 5 14 -1.</_>
        <_>
          19 7 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 12 14 -1.</_>
        <_>
          8 6 4 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 9 15 -1.</_>
        <_>
          14 0 3 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 7 4 -1.</_>
        <_>
          7 10 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 4 4 6 -1.</_>
        <_>
          23 4 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 12 21 3 -1.</_>
        <_>
          9 13 7 1 9.</_></rects>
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
          7 2 12 8 -1.</_>
        <_>
          7 6 12 4 2.</_></rects>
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
          5 0 9 6 -1.</_>
        <_>
          5 3 9 3 2.</_></rects>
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
          18 2 4 22 -1.</_>
        <_>
          20 2 2 22 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 14 12 -1.</_>
        <_>
          8 16 14 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 17 6 8 -1.</_>
        <_>
          16 21 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 18 6 -1.</_>
        <_>
          3 10 9 3 2.</_>
        <_>
          12 13 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 25 15 -1.</_>
        <_>
          0 8 25 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 12 3 -1.</_>
        <_>
          10 10 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 10 6 -1.</_>
        <_>
          9 6 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 6 3 -1.</_>
        <_>
          15 10 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 10 2 -1.</_>
        <_>
          9 15 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 19 13 4 -1.</_>
        <_>
          1 21 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 17 12 -1.</_>
        <_>
          2 14 17 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 9 4 12 -1.</_>
        <_>
          13 13 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 15 5 -1.</_>
        <_>
          11 15 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 8 2 9 -1.</_>
        <_>
          22 8 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 1 3 -1.</_>
        <_>
          0 5 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 21 18 4 -1.</_>
        <_>
          15 21 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 24 14 -1.</_>
        <_>
          0 5 12 7 2.</_>
        <_>
          12 12 12 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 4 10 -1.</_>
        <_>
          2 6 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 4 5 -1.</_>
        <_>
          2 9 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 6 8 -1.</_>
        <_>
          6 14 3 4 2.</_>
        <_>
          9 18 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 7 3 -1.</_>
        <_>
          9 1 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 12 18 -1.</_>
        <_>
          8 16 12 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 24 15 -1.</_>
        <_>
          9 11 8 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 19 14 6 -1.</_>
        <_>
          1 22 14 3 2.</_></rects>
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
          0 0 22 21 -1.</_>
        <_>
          11 0 11 21 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 18 12 -1.</_>
        <_>
          6 17 18 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 20 15 -1.</_>
        <_>
          5 14 20 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 9 9 12 -1.</_>
        <_>
          15 13 9 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 11 6 -1.</_>
        <_>
          3 8 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 18 3 -1.</_>
        <_>
          7 3 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 6 12 -1.</_>
        <_>
          14 6 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 23 15 2 -1.</_>
        <_>
          0 24 15 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 23 6 2 -1.</_>
        <_>
          21 23 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 9 3 -1.</_>
        <_>
          5 14 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 2 6 14 -1.</_>
        <_>
          19 2 3 7 2.</_>
        <_>
          22 9 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 9 8 -1.</_>
        <_>
          4 5 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 24 6 -1.</_>
        <_>
          9 10 8 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 8 6 -1.</_>
        <_>
          11 10 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 8 10 -1.</_>
        <_>
          16 10 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 10 15 -1.</_>
        <_>
          2 13 10 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 9 9 -1.</_>
        <_>
          3 15 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 16 12 6 -1.</_>
        <_>
          9 19 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 7 12 -1.</_>
        <_>
          7 19 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 20 6 -1.</_>
        <_>
          0 4 10 3 2.</_>
        <_>
          10 7 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 16 8 7 -1.</_>
        <_>
          7 16 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 8 4 -1.</_>
        <_>
          8 14 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 24 8 -1.</_>
        <_>
          0 8 12 4 2.</_>
        <_>
          12 12 12 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 19 6 6 -1.</_>
        <_>
          22 19 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 16 4 -1.</_>
        <_>
          2 10 8 2 2.</_>
        <_>
          10 12 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 4 6 12 -1.</_>
        <_>
          19 4 3 6 2.</_>
        <_>
          22 10 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 22 12 3 -1.</_>
        <_>
          7 22 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 10 20 -1.</_>
        <_>
          6 0 5 10 2.</_>
        <_>
          11 10 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 25 6 -1.</_>
        <_>
          0 17 25 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 11 1 12 -1.</_>
        <_>
          24 17 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 15 10 3 -1.</_>
        <_>
          10 16 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 3 2 -1.</_>
        <_>
          1 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 20 4 -1.</_>
        <_>
          4 3 10 2 2.</_>
        <_>
          14 5 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 14 9 11 -1.</_>
        <_>
          16 14 3 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 17 15 8 -1.</_>
        <_>
          5 21 15 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 8 3 -1.</_>
        <_>
          3 6 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 18 12 -1.</_>
        <_>
          2 6 18 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 6 3 -1.</_>
        <_>
          3 6 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 4 15 -1.</_>
        <_>
          16 10 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 8 7 -1.</_>
        <_>
          10 8 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 2 14 -1.</_>
        <_>
          2 8 1 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 10 3 -1.</_>
        <_>
          5 15 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 2 2 1 -1.</_>
        <_>
          19 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 24 6 -1.</_>
        <_>
          0 18 24 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 12 18 -1.</_>
        <_>
          10 11 12 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 8 15 -1.</_>
        <_>
          9 13 8 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 10 9 -1.</_>
        <_>
          9 16 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 17 18 3 -1.</_>
        <_>
          6 18 6 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 15 4 7 -1.</_>
        <_>
          13 15 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 8 11 -1.</_>
        <_>
          13 13 4 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 24 4 -1.</_>
        <_>
          1 1 12 2 2.</_>
        <_>
          13 3 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 14 18 -1.</_>
        <_>
          5 16 14 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 18 12 7 -1.</_>
        <_>
          17 18 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 21 18 -1.</_>
        <_>
          2 11 21 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 20 10 3 -1.</_>
        <_>
          6 20 5 3 2.</_></rects>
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
          4 3 18 17 -1.</_>
        <_>
          10 3 6 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 12 15 -1.</_>
        <_>
          2 15 12 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 17 11 6 -1.</_>
        <_>
          10 20 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 16 12 -1.</_>
        <_>
          2 11 16 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 18 18 -1.</_>
        <_>
          12 8 6 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 12 21 -1.</_>
        <_>
          9 2 4 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 20 6 4 -1.</_>
        <_>
          20 20 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 12 10 -1.</_>
        <_>
          14 14 4 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 8 3 6 -1.</_>
        <_>
          18 11 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 13 5 10 -1.</_>
        <_>
          17 18 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 6 6 -1.</_>
        <_>
          3 11 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 13 4 2 -1.</_>
        <_>
          18 14 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 9 12 -1.</_>
        <_>
          7 17 9 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 19 18 4 -1.</_>
        <_>
          4 21 18 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 7 3 -1.</_>
        <_>
          6 11 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 8 18 -1.</_>
        <_>
          8 3 4 9 2.</_>
        <_>
          12 12 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 12 16 -1.</_>
        <_>
          4 9 6 8 2.</_>
        <_>
          10 17 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 18 12 -1.</_>
        <_>
          4 14 18 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 5 9 -1.</_>
        <_>
          9 15 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 11 10 -1.</_>
        <_>
          12 7 11 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 6 10 -1.</_>
        <_>
          2 9 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 15 3 10 -1.</_>
        <_>
          12 20 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 22 5 -1.</_>
        <_>
          11 19 11 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 6 10 6 -1.</_>
        <_>
          15 6 5 3 2.</_>
        <_>
          20 9 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 14 9 -1.</_>
        <_>
          5 6 14 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 5 12 -1.</_>
        <_>
          0 9 5 6 2.</_></rects>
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
          1 21 5 4 -1.</_>
        <_>
          1 23 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 15 10 -1.</_>
        <_>
          12 2 5 10 3.</_></rects>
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
          0 7 21 10 -1.</_>
        <_>
          0 12 21 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 21 18 -1.</_>
        <_>
          9 7 7 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 9 18 -1.</_>
        <_>
          1 6 9 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 6 8 -1.</_>
        <_>
          5 4 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 24 4 -1.</_>
        <_>
          9 8 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 21 13 -1.</_>
        <_>
          7 8 7 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 6 10 -1.</_>
        <_>
          18 3 3 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 24 10 -1.</_>
        <_>
          1 15 24 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 24 18 1 -1.</_>
        <_>
          7 24 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 10 6 -1.</_>
        <_>
          13 13 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 14 6 -1.</_>
        <_>
          8 9 14 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 6 5 -1.</_>
        <_>
          9 8 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 16 7 8 -1.</_>
        <_>
          2 20 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 7 9 -1.</_>
        <_>
          10 16 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 4 16 -1.</_>
        <_>
          6 9 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 21 9 -1.</_>
        <_>
          8 0 7 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 21 15 -1.</_>
        <_>
          7 15 7 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 23 22 2 -1.</_>
        <_>
          0 24 22 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 24 6 -1.</_>
        <_>
          1 2 12 3 2.</_>
        <_>
          13 5 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 16 4 -1.</_>
        <_>
          1 3 8 2 2.</_>
        <_>
          9 5 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 9 20 -1.</_>
        <_>
          15 0 3 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 9 14 -1.</_>
        <_>
          11 16 9 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 23 15 -1.</_>
        <_>
          2 11 23 5 3.</_></rects>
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
          1 10 18 12 -1.</_>
        <_>
          1 14 18 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 17 6 -1.</_>
        <_>
          1 18 17 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 17 22 -1.</_>
        <_>
          1 12 17 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 18 9 -1.</_>
        <_>
          9 3 6 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 5 5 9 -1.</_>
        <_>
          11 8 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 12 3 -1.</_>
        <_>
          8 8 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 17 13 8 -1.</_>
        <_>
          0 21 13 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 15 1 -1.</_>
        <_>
          14 8 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 10 16 -1.</_>
        <_>
          9 9 5 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 17 24 8 -1.</_>
        <_>
          1 21 24 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 19 14 4 -1.</_>
        <_>
          2 21 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 22 14 -1.</_>
        <_>
          2 16 22 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 10 15 -1.</_>
        <_>
          4 10 10 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 15 9 -1.</_>
        <_>
          7 6 15 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 12 19 -1.</_>
        <_>
          12 6 6 19 2.</_></rects>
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
          1 15 22 2 -1.</_>
        <_>
          1 15 11 1 2.</_>
        <_>
          12 16 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 7 10 18 -1.</_>
        <_>
          13 13 10 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 12 9 -1.</_>
        <_>
          1 14 12 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 3 14 -1.</_>
        <_>
          0 17 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 19 12 4 -1.</_>
        <_>
          7 19 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 4 6 -1.</_>
        <_>
          17 12 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 3 3 -1.</_>
        <_>
          16 4 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 21 18 -1.</_>
        <_>
          7 6 7 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 7 10 -1.</_>
        <_>
          6 5 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 7 18 -1.</_>
        <_>
          16 11 7 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 16 3 6 -1.</_>
        <_>
          6 19 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 5 12 -1.</_>
        <_>
          3 16 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 7 8 -1.</_>
        <_>
          0 4 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 3 9 -1.</_>
        <_>
          6 10 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 17 16 -1.</_>
        <_>
          2 9 17 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 9 3 -1.</_>
        <_>
          1 15 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 4 2 -1.</_>
        <_>
          7 13 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 18 6 -1.</_>
        <_>
          11 4 6 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 12 4 10 -1.</_>
        <_>
          17 12 2 5 2.</_>
        <_>
          19 17 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 15 5 -1.</_>
        <_>
          10 13 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 4 2 -1.</_>
        <_>
          5 10 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 16 12 -1.</_>
        <_>
          1 10 16 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 10 14 -1.</_>
        <_>
          10 10 5 7 2.</_>
        <_>
          15 17 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 22 18 3 -1.</_>
        <_>
          13 22 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 2 1 3 -1.</_>
        <_>
          15 3 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 22 21 3 -1.</_>
        <_>
          4 23 21 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 21 12 4 -1.</_>
        <_>
          9 23 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 10 21 -1.</_>
        <_>
          14 11 10 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 16 10 6 -1.</_>
        <_>
          7 19 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 18 6 4 -1.</_>
        <_>
          4 20 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 2 3 -1.</_>
        <_>
          7 14 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 11 15 -1.</_>
        <_>
          2 15 11 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 17 18 5 -1.</_>
        <_>
          7 17 6 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 8 18 -1.</_>
        <_>
          0 8 8 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 10 3 -1.</_>
        <_>
          11 5 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 9 7 -1.</_>
        <_>
          11 6 3 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 13 3 -1.</_>
        <_>
          8 4 13 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 9 6 -1.</_>
        <_>
          11 3 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 21 21 -1.</_>
        <_>
          2 9 21 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 17 8 8 -1.</_>
        <_>
          21 17 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 17 18 -1.</_>
        <_>
          8 13 17 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 22 14 1 -1.</_>
        <_>
          15 22 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 14 15 -1.</_>
        <_>
          10 15 14 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 17 11 8 -1.</_>
        <_>
          10 21 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 13 3 10 -1.</_>
        <_>
          17 18 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 12 15 -1.</_>
        <_>
          12 2 6 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 15 9 -1.</_>
        <_>
          5 13 15 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 21 15 -1.</_>
        <_>
          11 8 7 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 11 1 14 -1.</_>
        <_>
          24 18 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 10 3 -1.</_>
        <_>
          7 8 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 23 10 2 -1.</_>
        <_>
          18 23 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 16 14 -1.</_>
        <_>
          8 2 8 7 2.</_>
        <_>
          16 9 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 15 24 -1.</_>
        <_>
          13 0 5 24 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 15 15 8 -1.</_>
        <_>
          3 19 15 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 9 7 12 -1.</_>
        <_>
          17 13 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 14 3 -1.</_>
        <_>
          5 9 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 14 12 -1.</_>
        <_>
          15 3 7 12 2.</_></rects>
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
          1 8 21 6 -1.</_>
        <_>
          8 10 7 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 8 12 -1.</_>
        <_>
          3 12 4 6 2.</_>
        <_>
          7 18 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 9 3 -1.</_>
        <_>
          4 11 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 8 10 -1.</_>
        <_>
          0 3 4 5 2.</_>
        <_>
          4 8 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 8 8 -1.</_>
        <_>
          14 16 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 18 1 -1.</_>
        <_>
          9 0 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 9 12 -1.</_>
        <_>
          8 7 9 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 18 1 -1.</_>
        <_>
          12 0 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 18 12 -1.</_>
        <_>
          0 3 9 6 2.</_>
        <_>
          9 9 9 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 12 18 -1.</_>
        <_>
          6 1 6 9 2.</_>
        <_>
          12 10 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 6 3 -1.</_>
        <_>
          7 15 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 4 -1.</_>
        <_>
          0 2 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 17 2 -1.</_>
        <_>
          2 15 17 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 8 1 -1.</_>
        <_>
          19 0 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 18 14 4 -1.</_>
        <_>
          10 20 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 11 12 -1.</_>
        <_>
          11 17 11 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 14 9 -1.</_>
        <_>
          2 12 14 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 8 8 6 -1.</_>
        <_>
          16 11 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 22 12 -1.</_>
        <_>
          2 6 11 6 2.</_>
        <_>
          13 12 11 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 19 2 3 -1.</_>
        <_>
          24 19 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 14 6 -1.</_>
        <_>
          9 12 7 3 2.</_>
        <_>
          16 15 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 15 3 -1.</_>
        <_>
          0 11 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 24 16 1 -1.</_>
        <_>
          8 24 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 14 2 -1.</_>
        <_>
          7 3 7 1 2.</_>
        <_>
          14 4 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 6 24 -1.</_>
        <_>
          8 8 2 8 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 9 14 -1.</_>
        <_>
          16 2 3 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 14 4 -1.</_>
        <_>
          8 2 7 2 2.</_>
        <_>
          15 4 7 2 2.</_></rects>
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
          0 19 1 6 -1.</_>
        <_>
          0 22 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 15 3 6 -1.</_>
        <_>
          12 17 3 2 3.</_></rects>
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
          9 12 11 3 -1.</_>
        <_>
          9 13 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 16 3 -1.</_>
        <_>
          9 14 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 6 13 -1.</_>
        <_>
          6 4 2 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 20 6 -1.</_>
        <_>
          1 5 20 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 7 9 -1.</_>
        <_>
          10 5 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 6 16 -1.</_>
        <_>
          9 16 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 20 15 -1.</_>
        <_>
          3 12 20 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 19 22 6 -1.</_>
        <_>
          3 22 22 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 16 21 -1.</_>
        <_>
          4 10 16 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 7 15 -1.</_>
        <_>
          14 8 7 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 16 18 -1.</_>
        <_>
          14 1 8 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 12 15 -1.</_>
        <_>
          12 8 6 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 19 12 -1.</_>
        <_>
          1 14 19 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 19 12 -1.</_>
        <_>
          6 17 19 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 23 8 2 -1.</_>
        <_>
          4 23 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 24 12 -1.</_>
        <_>
          0 13 24 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 16 9 8 -1.</_>
        <_>
          14 20 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 8 1 14 -1.</_>
        <_>
          24 15 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 10 3 -1.</_>
        <_>
          6 15 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 18 1 -1.</_>
        <_>
          14 0 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 9 9 9 -1.</_>
        <_>
          15 12 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 11 12 -1.</_>
        <_>
          2 19 11 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 13 21 12 -1.</_>
        <_>
          8 13 7 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 15 3 -1.</_>
        <_>
          11 4 5 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 18 10 -1.</_>
        <_>
          7 3 9 5 2.</_>
        <_>
          16 8 9 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 12 12 -1.</_>
        <_>
          13 1 6 6 2.</_>
        <_>
          19 7 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 20 10 5 -1.</_>
        <_>
          17 20 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 18 10 -1.</_>
        <_>
          2 10 9 5 2.</_>
        <_>
          11 15 9 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 17 6 -1.</_>
        <_>
          3 7 17 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 20 8 -1.</_>
        <_>
          0 11 10 4 2.</_>
        <_>
          10 15 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 23 12 2 -1.</_>
        <_>
          16 23 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 18 19 -1.</_>
        <_>
          7 4 6 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 14 3 -1.</_>
        <_>
          0 8 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 9 13 -1.</_>
        <_>
          7 4 3 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 5 12 -1.</_>
        <_>
          14 10 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 1 10 -1.</_>
        <_>
          0 16 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 9 4 15 -1.</_>
        <_>
          19 14 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 11 12 -1.</_>
        <_>
          9 14 11 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 17 18 4 -1.</_>
        <_>
          2 19 18 2 2.</_></rects>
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
          9 8 8 9 -1.</_>
        <_>
          9 11 8 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 24 1 -1.</_>
        <_>
          9 12 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 8 20 -1.</_>
        <_>
          8 1 4 10 2.</_>
        <_>
          12 11 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 17 16 8 -1.</_>
        <_>
          8 17 8 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 8 12 -1.</_>
        <_>
          4 7 8 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 2 2 12 -1.</_>
        <_>
          22 8 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 14 2 -1.</_>
        <_>
          2 12 14 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 14 10 -1.</_>
        <_>
          6 8 7 5 2.</_>
        <_>
          13 13 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 19 10 6 -1.</_>
        <_>
          10 22 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 16 16 8 -1.</_>
        <_>
          17 16 8 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 22 6 -1.</_>
        <_>
          11 19 11 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 14 3 -1.</_>
        <_>
          8 11 14 1 3.</_></rects>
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
          13 5 10 3 -1.</_>
        <_>
          13 6 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 14 3 -1.</_>
        <_>
          10 6 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 15 10 10 -1.</_>
        <_>
          8 15 5 5 2.</_>
        <_>
          13 20 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 4 24 -1.</_>
        <_>
          2 1 2 12 2.</_>
        <_>
          4 13 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 9 12 -1.</_>
        <_>
          12 16 9 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 4 15 -1.</_>
        <_>
          4 15 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 21 8 -1.</_>
        <_>
          1 9 21 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 3 6 3 -1.</_>
        <_>
          22 3 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 1 16 -1.</_>
        <_>
          1 8 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 19 4 -1.</_>
        <_>
          2 5 19 2 2.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
