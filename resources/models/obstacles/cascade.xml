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
      <maxWeakCount>53</maxWeakCount>
      <stageThreshold>-1.8691926002502441e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 1.0133607313036919e-02</internalNodes>
          <leafValues>
            -2.2488562762737274e-01 5.9521251916885376e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 -3.4434706321917474e-05</internalNodes>
          <leafValues>
            2.1672147512435913e-01 -5.0701892375946045e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -2.2799627913627774e-05</internalNodes>
          <leafValues>
            -5.4323357343673706e-01 2.2083100676536560e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -9.9268266931176186e-03</internalNodes>
          <leafValues>
            4.3727836012840271e-01 -1.9761441648006439e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -7.6742423698306084e-03</internalNodes>
          <leafValues>
            4.3878737092018127e-01 -1.2638895213603973e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 2.6334025897085667e-03</internalNodes>
          <leafValues>
            -1.4570188522338867e-01 3.9440420269966125e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -1.7331298440694809e-03</internalNodes>
          <leafValues>
            2.4336744844913483e-01 -2.7610296010971069e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -2.5997257232666016e-01</internalNodes>
          <leafValues>
            -6.2688297033309937e-01 8.0571971833705902e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 2.2595538757741451e-03</internalNodes>
          <leafValues>
            1.2608708441257477e-01 -3.6636185646057129e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 4.2007281444966793e-03</internalNodes>
          <leafValues>
            -1.4073507487773895e-01 3.5920548439025879e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 2.4626625236123800e-03</internalNodes>
          <leafValues>
            2.9180601239204407e-01 -1.5857851505279541e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -3.4194549079984426e-03</internalNodes>
          <leafValues>
            3.2453936338424683e-01 -1.3415591418743134e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 -2.7225466328673065e-04</internalNodes>
          <leafValues>
            -3.5990634560585022e-01 1.0566029697656631e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 -4.4016581960022449e-03</internalNodes>
          <leafValues>
            2.6418840885162354e-01 -1.4696080982685089e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 1.6721785068511963e-02</internalNodes>
          <leafValues>
            -7.6660647988319397e-02 5.3401082754135132e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -1.3575982302427292e-03</internalNodes>
          <leafValues>
            2.0350448787212372e-01 -1.8989425897598267e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 -1.4671350363641977e-03</internalNodes>
          <leafValues>
            2.4244490265846252e-01 -1.3335280120372772e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 4.1492655873298645e-02</internalNodes>
          <leafValues>
            6.0735046863555908e-02 -5.8389097452163696e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 1.8863615114241838e-03</internalNodes>
          <leafValues>
            -2.1607550978660583e-01 1.8113712966442108e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -1.8972225487232208e-02</internalNodes>
          <leafValues>
            -8.5423386096954346e-01 3.7813082337379456e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -1.4530641492456198e-03</internalNodes>
          <leafValues>
            1.6599179804325104e-01 -1.9416406750679016e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -1.8435704987496138e-03</internalNodes>
          <leafValues>
            3.7970730662345886e-01 -8.5591018199920654e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 -3.7044070195406675e-03</internalNodes>
          <leafValues>
            2.1401773393154144e-01 -1.3698667287826538e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -1.9070289563387632e-03</internalNodes>
          <leafValues>
            -3.5573029518127441e-01 8.7484888732433319e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 3.1174193136394024e-03</internalNodes>
          <leafValues>
            1.1320921033620834e-01 -3.4042578935623169e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 -1.7835710605140775e-04</internalNodes>
          <leafValues>
            3.0331510305404663e-01 -1.2065725028514862e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 2.6026573032140732e-03</internalNodes>
          <leafValues>
            -7.4180714786052704e-02 4.1083034873008728e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -3.9462447166442871e-03</internalNodes>
          <leafValues>
            2.2426073253154755e-01 -1.2363417446613312e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 6.8071700632572174e-02</internalNodes>
          <leafValues>
            4.1249416768550873e-02 -6.7643320560455322e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -1.5327011235058308e-02</internalNodes>
          <leafValues>
            2.9686889052391052e-01 -8.9140117168426514e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -2.5085592642426491e-04</internalNodes>
          <leafValues>
            1.8651349842548370e-01 -1.5099528431892395e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -7.9988557845354080e-03</internalNodes>
          <leafValues>
            1.7759285867214203e-01 -1.5886059403419495e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 2.4538832902908325e-01</internalNodes>
          <leafValues>
            -6.7598432302474976e-02 4.5552855730056763e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 1.2041397392749786e-02</internalNodes>
          <leafValues>
            8.6462818086147308e-02 -3.3069249987602234e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -5.8335345238447189e-03</internalNodes>
          <leafValues>
            -2.1569940447807312e-01 1.2178318202495575e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 -1.3844866771250963e-03</internalNodes>
          <leafValues>
            2.3188069462776184e-01 -1.1220178008079529e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -2.2532152943313122e-03</internalNodes>
          <leafValues>
            1.8025171756744385e-01 -1.2612296640872955e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 1.0681806132197380e-02</internalNodes>
          <leafValues>
            -8.1351444125175476e-02 3.4069082140922546e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 5.4041057825088501e-02</internalNodes>
          <leafValues>
            4.0205188095569611e-02 -6.2611997127532959e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -1.1774647980928421e-02</internalNodes>
          <leafValues>
            -4.3639391660690308e-01 4.2471062391996384e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -1.2635948136448860e-02</internalNodes>
          <leafValues>
            2.8558975458145142e-01 -9.0746827423572540e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 9.1908191097900271e-04</internalNodes>
          <leafValues>
            -1.3149011135101318e-01 1.8209931254386902e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 1.4944011345505714e-02</internalNodes>
          <leafValues>
            7.6218254864215851e-02 -2.9696089029312134e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 4.5052124187350273e-03</internalNodes>
          <leafValues>
            -5.8585900813341141e-02 3.7630197405815125e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -2.5303731672465801e-04</internalNodes>
          <leafValues>
            -2.9611730575561523e-01 8.6642391979694366e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -1.0245366021990776e-02</internalNodes>
          <leafValues>
            2.2052273154258728e-01 -9.2895090579986572e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 -2.3638734593987465e-02</internalNodes>
          <leafValues>
            2.6073721051216125e-01 -8.3273008465766907e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 1.7101049423217773e-02</internalNodes>
          <leafValues>
            3.8318000733852386e-02 -5.3278231620788574e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -2.7808628510683775e-03</internalNodes>
          <leafValues>
            3.8329750299453735e-01 -5.7868417352437973e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 2.3662066087126732e-03</internalNodes>
          <leafValues>
            -5.5888086557388306e-02 4.3247666954994202e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 4.2716562747955322e-01</internalNodes>
          <leafValues>
            -3.5343986004590988e-02 5.3660392761230469e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 2.0963960560038686e-04</internalNodes>
          <leafValues>
            9.7734235227108002e-02 -2.1665635704994202e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -1.3758512213826180e-02</internalNodes>
          <leafValues>
            2.5845831632614136e-01 -8.0832481384277344e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.9847068786621094e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 53 2.7252353727817535e-02</internalNodes>
          <leafValues>
            -2.1628543734550476e-01 6.1282551288604736e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -2.7322070673108101e-03</internalNodes>
          <leafValues>
            3.1953993439674377e-01 -2.6166287064552307e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -1.8766199937090278e-03</internalNodes>
          <leafValues>
            -5.1835900545120239e-01 1.2242136150598526e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -8.9709868188947439e-04</internalNodes>
          <leafValues>
            1.8014262616634369e-01 -3.1324025988578796e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 -1.3312151655554771e-02</internalNodes>
          <leafValues>
            4.0870240330696106e-01 -1.2486120313405991e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 9.3031793832778931e-02</internalNodes>
          <leafValues>
            8.7509803473949432e-02 -5.9468275308609009e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 -1.2363966088742018e-03</internalNodes>
          <leafValues>
            2.2182229161262512e-01 -2.1663695573806763e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 1.8030920997262001e-02</internalNodes>
          <leafValues>
            -1.0624077171087265e-01 5.2717077732086182e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 -9.7971397917717695e-04</internalNodes>
          <leafValues>
            -3.3431011438369751e-01 1.1678481847047806e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 5.8921216987073421e-03</internalNodes>
          <leafValues>
            -1.0963733494281769e-01 4.2649349570274353e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 -2.4252398870885372e-03</internalNodes>
          <leafValues>
            2.9656118154525757e-01 -1.3559415936470032e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -7.2237830609083176e-03</internalNodes>
          <leafValues>
            2.0514193177223206e-01 -1.7788712680339813e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -5.0347293727099895e-03</internalNodes>
          <leafValues>
            2.5998803973197937e-01 -1.2914675474166870e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -4.4495746260508895e-04</internalNodes>
          <leafValues>
            1.6563890874385834e-01 -2.4962618947029114e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 1.1894573981408030e-04</internalNodes>
          <leafValues>
            9.6648670732975006e-02 -3.1283113360404968e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 3.9736893959343433e-03</internalNodes>
          <leafValues>
            -1.0876972973346710e-01 2.7352041006088257e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -8.4193330258131027e-03</internalNodes>
          <leafValues>
            -3.6126694083213806e-01 8.2735471427440643e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 2.1903710067272186e-01</internalNodes>
          <leafValues>
            4.9788009375333786e-02 -5.4750418663024902e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 6.7708324640989304e-03</internalNodes>
          <leafValues>
            -1.3234196603298187e-01 2.6972490549087524e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -1.4929643366485834e-03</internalNodes>
          <leafValues>
            3.0164620280265808e-01 -9.5004834234714508e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 1.6525340033695102e-03</internalNodes>
          <leafValues>
            -8.8136188685894012e-02 3.1152299046516418e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 9.6291474997997284e-02</internalNodes>
          <leafValues>
            4.3685588985681534e-02 -6.6603225469589233e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -3.3295694738626480e-03</internalNodes>
          <leafValues>
            3.2881599664688110e-01 -8.4291115403175354e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 -2.9228404164314270e-03</internalNodes>
          <leafValues>
            3.7882760167121887e-01 -6.4004309475421906e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 2.1025654859840870e-03</internalNodes>
          <leafValues>
            -7.1104206144809723e-02 3.1750360131263733e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -3.8306701928377151e-02</internalNodes>
          <leafValues>
            -8.3188444375991821e-01 2.9808526858687401e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 -3.1661789864301682e-02</internalNodes>
          <leafValues>
            -6.3034921884536743e-01 2.8017617762088776e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 6.8863504566252232e-03</internalNodes>
          <leafValues>
            -3.6714538931846619e-02 6.7593401670455933e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 -4.6636690385639668e-03</internalNodes>
          <leafValues>
            2.5915455818176270e-01 -8.6324416100978851e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 2.9907345306128263e-03</internalNodes>
          <leafValues>
            -1.1084587872028351e-01 2.1168811619281769e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 3.3484217710793018e-03</internalNodes>
          <leafValues>
            7.8099459409713745e-02 -3.0308797955513000e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 2.7598463930189610e-03</internalNodes>
          <leafValues>
            -1.4935483038425446e-01 1.6348810493946075e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 -2.1790298819541931e-01</internalNodes>
          <leafValues>
            -6.2616711854934692e-01 4.9781195819377899e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 -4.8357443884015083e-03</internalNodes>
          <leafValues>
            1.7923729121685028e-01 -1.2132006138563156e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -5.1208343356847763e-03</internalNodes>
          <leafValues>
            -2.0582287013530731e-01 1.0737171024084091e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 1.8979934975504875e-03</internalNodes>
          <leafValues>
            1.0118730366230011e-01 -2.5409850478172302e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 -4.2889048345386982e-03</internalNodes>
          <leafValues>
            3.2966306805610657e-01 -6.8269118666648865e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 1.8648467084858567e-04</internalNodes>
          <leafValues>
            -1.7178472876548767e-01 1.2526778876781464e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 -1.1742405593395233e-02</internalNodes>
          <leafValues>
            2.1817465126514435e-01 -9.3650385737419128e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 5.9390917886048555e-04</internalNodes>
          <leafValues>
            8.5109435021877289e-02 -2.4968670308589935e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 6.7112118005752563e-01</internalNodes>
          <leafValues>
            -3.5206686705350876e-02 5.8667248487472534e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 -2.1844916045665741e-03</internalNodes>
          <leafValues>
            1.2976612150669098e-01 -1.6853766143321991e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 4.2833597399294376e-04</internalNodes>
          <leafValues>
            2.1681083738803864e-01 -1.0727086663246155e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 2.8909195214509964e-02</internalNodes>
          <leafValues>
            3.0513947829604149e-02 -6.8423670530319214e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 2.0322450436651707e-03</internalNodes>
          <leafValues>
            -7.5899936258792877e-02 2.9947137832641602e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 -5.5713090114295483e-04</internalNodes>
          <leafValues>
            1.6394126415252686e-01 -1.2061215937137604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 1.1185541370650753e-04</internalNodes>
          <leafValues>
            -1.6109788417816162e-01 1.2215057760477066e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 3.6322787404060364e-02</internalNodes>
          <leafValues>
            2.7994956821203232e-02 -6.5435504913330078e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 2.4893828667700291e-03</internalNodes>
          <leafValues>
            -1.0489805787801743e-01 1.7672674357891083e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 -5.7177031412720680e-03</internalNodes>
          <leafValues>
            2.7363210916519165e-01 -7.8788667917251587e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 3.7354584783315659e-02</internalNodes>
          <leafValues>
            2.1609686315059662e-02 -8.8028776645660400e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 6.4412331581115723e-01</internalNodes>
          <leafValues>
            -4.3092306703329086e-02 4.8157817125320435e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -5.7624392211437225e-03</internalNodes>
          <leafValues>
            4.4634336233139038e-01 -3.6198772490024567e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 2.9054030164843425e-05</internalNodes>
          <leafValues>
            -1.3404130935668945e-01 1.2443465739488602e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 1.1033826740458608e-03</internalNodes>
          <leafValues>
            5.3552445024251938e-02 -3.1781497597694397e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 -1.5306293498724699e-03</internalNodes>
          <leafValues>
            1.8840226531028748e-01 -8.9955404400825500e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 1.2703177053481340e-03</internalNodes>
          <leafValues>
            -1.0027591139078140e-01 1.7573723196983337e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 -1.8108122458215803e-04</internalNodes>
          <leafValues>
            8.5957683622837067e-02 -2.1425068378448486e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 -1.9237231463193893e-03</internalNodes>
          <leafValues>
            -2.7084824442863464e-01 6.5522268414497375e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 -3.8138718809932470e-04</internalNodes>
          <leafValues>
            1.7735487222671509e-01 -9.9720850586891174e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.7457005977630615e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 112 1.5001241117715836e-02</internalNodes>
          <leafValues>
            -1.8263189494609833e-01 4.9169614911079407e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 -3.7950454279780388e-03</internalNodes>
          <leafValues>
            3.2925260066986084e-01 -2.9771697521209717e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 -6.2248291214928031e-04</internalNodes>
          <leafValues>
            1.6513407230377197e-01 -3.2947674393653870e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 -1.3504369184374809e-02</internalNodes>
          <leafValues>
            3.6898612976074219e-01 -1.3537546992301941e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 -5.5449426174163818e-01</internalNodes>
          <leafValues>
            7.7085262537002563e-01 -6.2287390232086182e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 -1.0632261633872986e-02</internalNodes>
          <leafValues>
            4.0624940395355225e-01 -1.1490424722433090e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 -8.4667827468365431e-04</internalNodes>
          <leafValues>
            -4.1888675093650818e-01 1.2228547781705856e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -9.9688221234828234e-04</internalNodes>
          <leafValues>
            2.6959583163261414e-01 -1.4354476332664490e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 -1.1310535483062267e-03</internalNodes>
          <leafValues>
            1.6089232265949249e-01 -2.2715318202972412e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -8.6359027773141861e-03</internalNodes>
          <leafValues>
            2.3205786943435669e-01 -1.3928510248661041e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 3.5055166482925415e-01</internalNodes>
          <leafValues>
            -7.6072245836257935e-02 5.0756508111953735e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 -9.9642551504075527e-04</internalNodes>
          <leafValues>
            1.4178001880645752e-01 -2.2994974255561829e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -4.7493409365415573e-03</internalNodes>
          <leafValues>
            2.5462663173675537e-01 -1.0277629643678665e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 8.3381338045001030e-03</internalNodes>
          <leafValues>
            -9.5517650246620178e-02 2.8701654076576233e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 -3.4791357815265656e-02</internalNodes>
          <leafValues>
            -5.2209132909774780e-01 5.7102560997009277e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 -1.3882957864552736e-03</internalNodes>
          <leafValues>
            2.0320056378841400e-01 -1.3485138118267059e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 3.4422151744365692e-02</internalNodes>
          <leafValues>
            5.1059480756521225e-02 -5.3328865766525269e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 6.3254963606595993e-03</internalNodes>
          <leafValues>
            -8.6938321590423584e-02 3.0535811185836792e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 7.3214955627918243e-03</internalNodes>
          <leafValues>
            -8.6708582937717438e-02 3.0362963676452637e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 -7.2720963507890701e-03</internalNodes>
          <leafValues>
            2.5722780823707581e-01 -9.4331800937652588e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 2.8119459748268127e-03</internalNodes>
          <leafValues>
            -8.3212681114673615e-02 2.8886529803276062e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 6.7113459110260010e-02</internalNodes>
          <leafValues>
            3.3462814986705780e-02 -6.8953329324722290e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 -2.1695934236049652e-02</internalNodes>
          <leafValues>
            -4.5137280225753784e-01 4.7582112252712250e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 1.0918695479631424e-02</internalNodes>
          <leafValues>
            -7.3170468211174011e-02 3.4268677234649658e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 -5.8258771896362305e-03</internalNodes>
          <leafValues>
            2.2031019628047943e-01 -8.7280191481113434e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 -2.2005985956639051e-03</internalNodes>
          <leafValues>
            2.1049067378044128e-01 -9.5622442662715912e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 -1.0469096712768078e-02</internalNodes>
          <leafValues>
            1.3402536511421204e-01 -1.7780429124832153e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 -1.3572947122156620e-02</internalNodes>
          <leafValues>
            -4.4259107112884521e-01 4.9282655119895935e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 -9.5208926359191537e-04</internalNodes>
          <leafValues>
            1.0492819547653198e-01 -2.0632629096508026e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 9.3702605227008462e-05</internalNodes>
          <leafValues>
            2.0667350292205811e-01 -1.2948627769947052e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 -5.4182442836463451e-03</internalNodes>
          <leafValues>
            3.8924407958984375e-01 -5.2483838051557541e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 5.9322634479030967e-04</internalNodes>
          <leafValues>
            7.1431986987590790e-02 -3.2189220190048218e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 7.0797337684780359e-05</internalNodes>
          <leafValues>
            -2.3963269591331482e-01 8.3562202751636505e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 -2.3331766948103905e-02</internalNodes>
          <leafValues>
            7.4937987327575684e-01 -2.7160180732607841e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 5.4356567561626434e-03</internalNodes>
          <leafValues>
            -4.3626092374324799e-02 3.6978653073310852e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 9.7447761800140142e-04</internalNodes>
          <leafValues>
            -8.8958010077476501e-02 1.9668224453926086e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 2.7290597790852189e-04</internalNodes>
          <leafValues>
            6.4626306295394897e-02 -2.9687407612800598e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 -3.4723356366157532e-03</internalNodes>
          <leafValues>
            -3.6692908406257629e-01 5.2284579724073410e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 9.6629358828067780e-02</internalNodes>
          <leafValues>
            3.3780407160520554e-02 -5.6485027074813843e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 2.5059790350496769e-03</internalNodes>
          <leafValues>
            -1.1612549424171448e-01 1.7357175052165985e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 -8.0049429088830948e-03</internalNodes>
          <leafValues>
            2.1005053818225861e-01 -8.8208407163619995e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 -6.9266697391867638e-04</internalNodes>
          <leafValues>
            2.1134644746780396e-01 -8.3484381437301636e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 4.4122617691755295e-03</internalNodes>
          <leafValues>
            6.0014642775058746e-02 -2.8392288088798523e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 -5.1922403508797288e-04</internalNodes>
          <leafValues>
            -2.2166869044303894e-01 7.4867561459541321e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 -1.8287466082256287e-04</internalNodes>
          <leafValues>
            1.7285953462123871e-01 -1.0168059915304184e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 3.9987304806709290e-01</internalNodes>
          <leafValues>
            -4.1609138250350952e-02 4.0751761198043823e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 -1.1849092319607735e-02</internalNodes>
          <leafValues>
            3.3310672640800476e-01 -5.7676795870065689e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 -8.8637508451938629e-03</internalNodes>
          <leafValues>
            3.1837007403373718e-01 -5.6815318763256073e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 -1.6224361024796963e-03</internalNodes>
          <leafValues>
            2.1864251792430878e-01 -8.3131611347198486e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 8.0946050584316254e-03</internalNodes>
          <leafValues>
            3.5894535481929779e-02 -5.0165778398513794e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 -7.1907062083482742e-03</internalNodes>
          <leafValues>
            3.3860772848129272e-01 -5.0942882895469666e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 -5.9198057278990746e-03</internalNodes>
          <leafValues>
            -5.1686054468154907e-01 3.3151935786008835e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 1.1571684808586724e-05</internalNodes>
          <leafValues>
            1.2744483351707458e-01 -1.2284420430660248e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 -1.8332042964175344e-04</internalNodes>
          <leafValues>
            1.1245976388454437e-01 -1.5754523873329163e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -5.2668810822069645e-03</internalNodes>
          <leafValues>
            3.0133563280105591e-01 -5.6360855698585510e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 -2.1591514348983765e-02</internalNodes>
          <leafValues>
            -5.5820196866989136e-01 3.3340629190206528e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 -2.8020504117012024e-01</internalNodes>
          <leafValues>
            6.5280520915985107e-01 -3.0476037412881851e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 3.7650477141141891e-02</internalNodes>
          <leafValues>
            -2.8346568346023560e-02 5.1032412052154541e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 -4.8342772061005235e-04</internalNodes>
          <leafValues>
            1.5807981789112091e-01 -1.0075327754020691e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 1.7333779484033585e-02</internalNodes>
          <leafValues>
            3.7063781172037125e-02 -4.0955966711044312e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.8041110038757324e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 171 2.2187085822224617e-02</internalNodes>
          <leafValues>
            -1.7863982915878296e-01 4.4373077154159546e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 -1.6062345355749130e-02</internalNodes>
          <leafValues>
            3.0893096327781677e-01 -2.1577355265617371e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 1.8323486438021064e-04</internalNodes>
          <leafValues>
            -4.0054857730865479e-01 1.2848983705043793e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 -7.1606636047363281e-01</internalNodes>
          <leafValues>
            7.7722167968750000e-01 -5.1736947149038315e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 -1.4396045356988907e-02</internalNodes>
          <leafValues>
            2.7192482352256775e-01 -1.3147053122520447e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 -6.6055720672011375e-03</internalNodes>
          <leafValues>
            2.9141369462013245e-01 -1.4779572188854218e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 -2.9194592498242855e-03</internalNodes>
          <leafValues>
            2.3911936581134796e-01 -1.3418057560920715e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 4.1833531577140093e-04</internalNodes>
          <leafValues>
            9.9599249660968781e-02 -3.3137932419776917e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 1.5322409570217133e-02</internalNodes>
          <leafValues>
            -1.2473777681589127e-01 2.5293812155723572e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 -4.4519640505313873e-04</internalNodes>
          <leafValues>
            1.6823379695415497e-01 -2.4024476110935211e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 1.0511945933103561e-02</internalNodes>
          <leafValues>
            -8.9747630059719086e-02 3.6526185274124146e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 -2.6314926147460938e-01</internalNodes>
          <leafValues>
            -5.5190169811248779e-01 5.3304020315408707e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 3.6188792437314987e-02</internalNodes>
          <leafValues>
            6.5040275454521179e-02 -4.2798602581024170e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 2.0696311257779598e-03</internalNodes>
          <leafValues>
            -1.1034606397151947e-01 2.4730205535888672e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 -6.1815418303012848e-03</internalNodes>
          <leafValues>
            3.9455896615982056e-01 -6.2268238514661789e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 -8.2105128094553947e-03</internalNodes>
          <leafValues>
            2.0659351348876953e-01 -1.1152680963277817e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 4.5855590142309666e-03</internalNodes>
          <leafValues>
            -1.3997304439544678e-01 2.2266326844692230e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 6.8714424967765808e-02</internalNodes>
          <leafValues>
            4.8760417848825455e-02 -6.2823951244354248e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 -6.8386448547244072e-03</internalNodes>
          <leafValues>
            2.2646416723728180e-01 -1.0846043378114700e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 -6.0343444347381592e-03</internalNodes>
          <leafValues>
            2.0205220580101013e-01 -1.2831699848175049e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 3.6826664209365845e-01</internalNodes>
          <leafValues>
            -6.7886523902416229e-02 5.1115626096725464e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 -3.6349275615066290e-04</internalNodes>
          <leafValues>
            1.1493370682001114e-01 -2.0157106220722198e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 5.2484711632132530e-03</internalNodes>
          <leafValues>
            -3.5523105412721634e-02 6.1914205551147461e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 5.6013666093349457e-02</internalNodes>
          <leafValues>
            3.2958243042230606e-02 -7.3581057786941528e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 -9.9145378917455673e-03</internalNodes>
          <leafValues>
            2.6149344444274902e-01 -9.9171012639999390e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 -1.6488332767039537e-03</internalNodes>
          <leafValues>
            1.8099133670330048e-01 -1.3753497600555420e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 -1.7924092710018158e-02</internalNodes>
          <leafValues>
            -4.9314060807228088e-01 5.9697985649108887e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 -7.0378449745476246e-03</internalNodes>
          <leafValues>
            1.6151721775531769e-01 -1.3051152229309082e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 -1.7797898501157761e-02</internalNodes>
          <leafValues>
            2.4999174475669861e-01 -8.3267301321029663e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 -4.7769484808668494e-04</internalNodes>
          <leafValues>
            1.1278974264860153e-01 -2.1712251007556915e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 -3.9282571524381638e-03</internalNodes>
          <leafValues>
            2.3056311905384064e-01 -1.0681954771280289e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 8.2404026761651039e-04</internalNodes>
          <leafValues>
            -1.6384664177894592e-01 1.1756296455860138e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 7.2719575837254524e-03</internalNodes>
          <leafValues>
            -5.0609327852725983e-02 3.8158306479454041e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 -4.7258529812097549e-03</internalNodes>
          <leafValues>
            3.8313907384872437e-01 -4.9368008971214294e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 8.6685956921428442e-04</internalNodes>
          <leafValues>
            6.1677213758230209e-02 -3.0578628182411194e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 -3.4782579168677330e-03</internalNodes>
          <leafValues>
            2.6094710826873779e-01 -7.6071098446846008e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 2.4046868085861206e-02</internalNodes>
          <leafValues>
            2.3724623024463654e-02 -8.4972667694091797e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 -9.2062447220087051e-04</internalNodes>
          <leafValues>
            -2.4431866407394409e-01 7.6397366821765900e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 -8.5596687858924270e-04</internalNodes>
          <leafValues>
            2.2352959215641022e-01 -8.0796673893928528e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 3.3568115904927254e-03</internalNodes>
          <leafValues>
            -9.7266249358654022e-02 1.7771574854850769e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 -3.1152525544166565e-01</internalNodes>
          <leafValues>
            -8.4877514839172363e-01 2.0179502665996552e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 -3.3298914786428213e-04</internalNodes>
          <leafValues>
            1.0277660936117172e-01 -1.6901458799839020e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 7.0509081706404686e-04</internalNodes>
          <leafValues>
            1.9353853166103363e-01 -9.3024551868438721e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 -7.7194869518280029e-03</internalNodes>
          <leafValues>
            2.3461765050888062e-01 -7.8313529491424561e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 1.9141528755426407e-02</internalNodes>
          <leafValues>
            3.4444913268089294e-02 -5.1159012317657471e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 -3.5199699923396111e-03</internalNodes>
          <leafValues>
            1.8149402737617493e-01 -1.0275297611951828e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 3.4269588068127632e-03</internalNodes>
          <leafValues>
            -9.7587421536445618e-02 1.6908457875251770e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 4.2674713768064976e-04</internalNodes>
          <leafValues>
            7.5792811810970306e-02 -2.1655412018299103e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 2.6017304509878159e-02</internalNodes>
          <leafValues>
            2.0567862316966057e-02 -6.8288719654083252e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 2.3995279334485531e-03</internalNodes>
          <leafValues>
            -5.3246177732944489e-02 2.9043048620223999e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 -1.9668699242174625e-03</internalNodes>
          <leafValues>
            -2.2341050207614899e-01 7.1114644408226013e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 3.9459200343117118e-04</internalNodes>
          <leafValues>
            7.8633569180965424e-02 -2.1621680259704590e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 -8.7291263043880463e-03</internalNodes>
          <leafValues>
            4.4187676906585693e-01 -4.1937135159969330e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 7.1756285615265369e-04</internalNodes>
          <leafValues>
            -1.2646493315696716e-01 1.3231857120990753e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 -6.1019044369459152e-03</internalNodes>
          <leafValues>
            4.2544779181480408e-01 -4.0105640888214111e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 1.1470301542431116e-03</internalNodes>
          <leafValues>
            -3.0481085181236267e-02 5.0411343574523926e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 2.8950232081115246e-04</internalNodes>
          <leafValues>
            7.6424501836299896e-02 -2.1500021219253540e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 226 3.5097849369049072e-01</internalNodes>
          <leafValues>
            -3.0733421444892883e-02 5.2820098400115967e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 227 -5.0927437841892242e-03</internalNodes>
          <leafValues>
            1.5609660744667053e-01 -1.0343644767999649e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 -1.8834149464964867e-02</internalNodes>
          <leafValues>
            -4.8144549131393433e-01 3.4043569117784500e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.7136515378952026e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 229 1.7971675843000412e-02</internalNodes>
          <leafValues>
            -2.0126870274543762e-01 4.9362412095069885e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 1.0639395564794540e-02</internalNodes>
          <leafValues>
            -1.8006716668605804e-01 3.1968376040458679e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 231 3.5600194241851568e-03</internalNodes>
          <leafValues>
            -1.1636108160018921e-01 2.8932043910026550e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 -5.6507593393325806e-01</internalNodes>
          <leafValues>
            5.8949118852615356e-01 -5.9444483369588852e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 3.8708192296326160e-03</internalNodes>
          <leafValues>
            -8.5989199578762054e-02 3.8014996051788330e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 1.3309628702700138e-03</internalNodes>
          <leafValues>
            1.0654375702142715e-01 -3.3766329288482666e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 -4.8704613000154495e-03</internalNodes>
          <leafValues>
            -4.1672796010971069e-01 8.0317310988903046e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 -2.3071961477398872e-03</internalNodes>
          <leafValues>
            2.0215068757534027e-01 -1.5680389106273651e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 -2.0860764198005199e-03</internalNodes>
          <leafValues>
            2.5715604424476624e-01 -1.1377178132534027e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 238 -1.5572661533951759e-02</internalNodes>
          <leafValues>
            2.7477553486824036e-01 -1.0712392628192902e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 -7.0482672890648246e-04</internalNodes>
          <leafValues>
            1.4620694518089294e-01 -2.2813415527343750e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 -4.8202835023403168e-03</internalNodes>
          <leafValues>
            1.6651017963886261e-01 -1.7525579035282135e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 2.6217408478260040e-02</internalNodes>
          <leafValues>
            7.0272654294967651e-02 -4.0007340908050537e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 2.4121268652379513e-03</internalNodes>
          <leafValues>
            -8.1010177731513977e-02 3.4480294585227966e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 243 -4.1725229471921921e-02</internalNodes>
          <leafValues>
            -5.2159023284912109e-01 5.2702248096466064e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 -7.4619143269956112e-03</internalNodes>
          <leafValues>
            2.3394371569156647e-01 -1.0236790776252747e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 3.6464491859078407e-03</internalNodes>
          <leafValues>
            -1.1152005940675735e-01 2.0275497436523438e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 4.1758924722671509e-02</internalNodes>
          <leafValues>
            3.2246749848127365e-02 -6.4786553382873535e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 247 -3.2875512260943651e-03</internalNodes>
          <leafValues>
            1.8054109811782837e-01 -1.1803337931632996e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 248 1.8895992543548346e-03</internalNodes>
          <leafValues>
            -6.0910776257514954e-02 3.7937742471694946e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 -9.0481573715806007e-04</internalNodes>
          <leafValues>
            -3.1067866086959839e-01 7.1753025054931641e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 250 -1.2579057365655899e-03</internalNodes>
          <leafValues>
            2.0651279389858246e-01 -8.5798114538192749e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 251 -8.2312691956758499e-03</internalNodes>
          <leafValues>
            1.5385994315147400e-01 -1.3023878633975983e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 -9.5954705029726028e-03</internalNodes>
          <leafValues>
            2.3463641107082367e-01 -8.3779327571392059e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 -2.9354723665164784e-05</internalNodes>
          <leafValues>
            1.0792835056781769e-01 -1.8978586792945862e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 -1.9109122222289443e-03</internalNodes>
          <leafValues>
            -3.3907955884933472e-01 6.2874637544155121e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 2.0490451715886593e-03</internalNodes>
          <leafValues>
            1.8667450547218323e-01 -1.1275538802146912e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 256 -1.9816432148218155e-02</internalNodes>
          <leafValues>
            1.7034161090850830e-01 -1.2017580121755600e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 257 3.3239558339118958e-01</internalNodes>
          <leafValues>
            -5.5658720433712006e-02 3.8500079512596130e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 -5.0658348482102156e-04</internalNodes>
          <leafValues>
            1.7253787815570831e-01 -1.1546837538480759e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 1.0017892718315125e-01</internalNodes>
          <leafValues>
            2.3399179801344872e-02 -7.9146593809127808e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 260 -1.6003919765353203e-02</internalNodes>
          <leafValues>
            -4.4667163491249084e-01 3.3218078315258026e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 -1.6279710689559579e-03</internalNodes>
          <leafValues>
            2.1231994032859802e-01 -8.9575178921222687e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 -5.8330539613962173e-03</internalNodes>
          <leafValues>
            1.9967609643936157e-01 -1.0130064934492111e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 5.1284478977322578e-03</internalNodes>
          <leafValues>
            -1.0484896600246429e-01 1.7592661082744598e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 5.5081520229578018e-02</internalNodes>
          <leafValues>
            2.7994822710752487e-02 -6.7868804931640625e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 265 -2.1039251238107681e-02</internalNodes>
          <leafValues>
            -4.7748211026191711e-01 3.7283021956682205e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 266 -6.2503141816705465e-04</internalNodes>
          <leafValues>
            1.3471013307571411e-01 -1.3847932219505310e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 267 5.1284232176840305e-04</internalNodes>
          <leafValues>
            -1.4509791135787964e-01 1.2048081308603287e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 -3.8585923612117767e-03</internalNodes>
          <leafValues>
            3.1529590487480164e-01 -5.8719541877508163e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 -9.2499773018062115e-05</internalNodes>
          <leafValues>
            -1.9494040310382843e-01 8.8486604392528534e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 270 -6.6587049514055252e-04</internalNodes>
          <leafValues>
            1.8953658640384674e-01 -1.0086638480424881e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 1.5069668181240559e-02</internalNodes>
          <leafValues>
            -4.5036077499389648e-02 3.5510104894638062e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 4.8040924593806267e-04</internalNodes>
          <leafValues>
            5.4021965712308884e-02 -3.1037858128547668e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 273 -1.3607911532744765e-03</internalNodes>
          <leafValues>
            1.3652202486991882e-01 -1.1338166892528534e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 274 2.1910198032855988e-02</internalNodes>
          <leafValues>
            3.5548090934753418e-02 -4.7409692406654358e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 275 -1.9413366680964828e-04</internalNodes>
          <leafValues>
            1.5831248462200165e-01 -9.9654898047447205e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 -1.0643969289958477e-02</internalNodes>
          <leafValues>
            -3.8690492510795593e-01 3.7576012313365936e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 9.2021912336349487e-02</internalNodes>
          <leafValues>
            -2.6498381048440933e-02 6.0173851251602173e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 -7.3272930458188057e-03</internalNodes>
          <leafValues>
            2.0448495447635651e-01 -8.0856092274188995e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 279 1.2239146046340466e-02</internalNodes>
          <leafValues>
            6.6360719501972198e-02 -2.5384286046028137e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 -2.2637653164565563e-03</internalNodes>
          <leafValues>
            -1.8867897987365723e-01 8.1198543310165405e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 8.7663978338241577e-03</internalNodes>
          <leafValues>
            -7.4575871229171753e-02 2.1095824241638184e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 -4.9928370863199234e-02</internalNodes>
          <leafValues>
            -5.2551645040512085e-01 3.3085081726312637e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 282 -1.0530544444918633e-02</internalNodes>
          <leafValues>
            2.1738220751285553e-01 -7.4149742722511292e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 283 -7.6659757178276777e-04</internalNodes>
          <leafValues>
            9.8606795072555542e-02 -1.6482993960380554e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 284 -4.9856881378218532e-04</internalNodes>
          <leafValues>
            2.3491692543029785e-01 -6.5996982157230377e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 285 -8.1648239865899086e-03</internalNodes>
          <leafValues>
            1.4798957109451294e-01 -1.0811066627502441e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 286 1.1224951595067978e-02</internalNodes>
          <leafValues>
            -4.7368489205837250e-02 3.9554506540298462e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 287 1.8739838153123856e-02</internalNodes>
          <leafValues>
            2.2568985819816589e-02 -7.4674320220947266e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.8954561948776245e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 288 2.8599608689546585e-02</internalNodes>
          <leafValues>
            -2.0650772750377655e-01 4.6838515996932983e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 289 -3.9528690278530121e-02</internalNodes>
          <leafValues>
            4.3713143467903137e-01 -1.1819113045930862e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 290 4.7757758875377476e-04</internalNodes>
          <leafValues>
            1.2033250182867050e-01 -3.7066352367401123e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 291 -8.6813338566571474e-04</internalNodes>
          <leafValues>
            -4.2987376451492310e-01 7.0820972323417664e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 292 2.3647304624319077e-02</internalNodes>
          <leafValues>
            -9.2369817197322845e-02 3.0227905511856079e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 293 -3.5108579322695732e-03</internalNodes>
          <leafValues>
            2.1882635354995728e-01 -1.5618605911731720e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 294 1.6960473731160164e-03</internalNodes>
          <leafValues>
            -9.2376835644245148e-02 2.7315244078636169e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 295 -3.3831354230642319e-03</internalNodes>
          <leafValues>
            2.7900606393814087e-01 -1.0463929921388626e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 296 -5.9452950954437256e-02</internalNodes>
          <leafValues>
            -5.7178032398223877e-01 4.7662209719419479e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 297 5.7847350835800171e-02</internalNodes>
          <leafValues>
            3.7319686263799667e-02 -6.6193628311157227e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 298 4.0027666836977005e-03</internalNodes>
          <leafValues>
            -7.9887904226779938e-02 3.3534201979637146e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 299 -1.0439267382025719e-02</internalNodes>
          <leafValues>
            1.2667275965213776e-01 -2.1493649482727051e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 300 -3.4745875746011734e-03</internalNodes>
          <leafValues>
            2.4667011201381683e-01 -1.1291833221912384e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 301 4.6963137388229370e-01</internalNodes>
          <leafValues>
            -4.6207845211029053e-02 5.6483578681945801e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 302 -9.4476214144378901e-04</internalNodes>
          <leafValues>
            1.2279877811670303e-01 -2.0313423871994019e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 303 -1.2332171201705933e-02</internalNodes>
          <leafValues>
            2.0987112820148468e-01 -1.2305080890655518e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 304 8.6741801351308823e-03</internalNodes>
          <leafValues>
            -9.4944976270198822e-02 2.4519211053848267e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 305 5.9355501434765756e-05</internalNodes>
          <leafValues>
            -2.5640892982482910e-01 9.8631784319877625e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 -3.4725636942312121e-04</internalNodes>
          <leafValues>
            1.9375620782375336e-01 -1.1537969112396240e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 307 1.5028445050120354e-03</internalNodes>
          <leafValues>
            7.2564683854579926e-02 -2.5901800394058228e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 308 2.9942051041871309e-03</internalNodes>
          <leafValues>
            -5.9673611074686050e-02 3.3973237872123718e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 309 9.7842246294021606e-02</internalNodes>
          <leafValues>
            -2.4741662666201591e-02 7.3693364858627319e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 310 -4.8464339226484299e-02</internalNodes>
          <leafValues>
            -6.4388620853424072e-01 3.4504018723964691e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 311 -7.7209100127220154e-02</internalNodes>
          <leafValues>
            -6.8986845016479492e-01 2.2429721429944038e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 312 -2.8206103015691042e-03</internalNodes>
          <leafValues>
            2.1929423511028290e-01 -9.0813279151916504e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 313 2.1215625107288361e-02</internalNodes>
          <leafValues>
            3.5773932933807373e-02 -5.6569910049438477e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 314 -1.4598947018384933e-02</internalNodes>
          <leafValues>
            2.7211028337478638e-01 -7.7150203287601471e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 315 1.5196288004517555e-03</internalNodes>
          <leafValues>
            -8.1611439585685730e-02 2.2149607539176941e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 316 -9.8112924024462700e-04</internalNodes>
          <leafValues>
            -2.8102871775627136e-01 6.4742036163806915e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 317 3.4737202804535627e-03</internalNodes>
          <leafValues>
            -8.1755854189395905e-02 2.1560709178447723e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 304 -1.3055707328021526e-02</internalNodes>
          <leafValues>
            2.3401725292205811e-01 -7.2498805820941925e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 318 -1.6240157186985016e-02</internalNodes>
          <leafValues>
            -4.8445481061935425e-01 4.1025996208190918e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 319 1.1097751121269539e-04</internalNodes>
          <leafValues>
            7.2441168129444122e-02 -2.1587742865085602e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 320 -9.7005274146795273e-03</internalNodes>
          <leafValues>
            1.8795667588710785e-01 -8.9996650815010071e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 321 -4.3300632387399673e-04</internalNodes>
          <leafValues>
            1.1173021793365479e-01 -1.5249201655387878e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 322 1.0473515093326569e-01</internalNodes>
          <leafValues>
            3.5968285053968430e-02 -4.6938693523406982e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 312 3.0697006732225418e-03</internalNodes>
          <leafValues>
            -8.1284753978252411e-02 1.9756036996841431e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 323 -2.1100128069519997e-03</internalNodes>
          <leafValues>
            -2.3380073904991150e-01 7.4260108172893524e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 324 2.3304861038923264e-02</internalNodes>
          <leafValues>
            6.0461658984422684e-02 -3.3526536822319031e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 325 3.8491892628371716e-03</internalNodes>
          <leafValues>
            -6.2395755201578140e-02 2.9622253775596619e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 326 -7.1858917362987995e-03</internalNodes>
          <leafValues>
            -4.7706243395805359e-01 3.6919239908456802e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 327 -1.3285570312291384e-03</internalNodes>
          <leafValues>
            2.0405486226081848e-01 -8.3415195345878601e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 328 -8.2764768600463867e-01</internalNodes>
          <leafValues>
            -6.5727555751800537e-01 2.5294508785009384e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 329 -2.4174253921955824e-03</internalNodes>
          <leafValues>
            1.8452279269695282e-01 -8.1916064023971558e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 330 4.9126369412988424e-04</internalNodes>
          <leafValues>
            -2.1343438327312469e-01 9.1490902006626129e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 331 -6.7959070205688477e-02</internalNodes>
          <leafValues>
            -6.6924053430557251e-01 2.2727502509951591e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 332 -1.2344924733042717e-02</internalNodes>
          <leafValues>
            -3.6688929796218872e-01 3.8733374327421188e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 333 2.8636609204113483e-03</internalNodes>
          <leafValues>
            -5.4239947348833084e-02 3.0575045943260193e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 334 5.9031967073678970e-02</internalNodes>
          <leafValues>
            3.1164955347776413e-02 -4.7477349638938904e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 335 1.6710299998521805e-02</internalNodes>
          <leafValues>
            -6.9686561822891235e-02 2.3224878311157227e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 336 -1.9101332873106003e-02</internalNodes>
          <leafValues>
            1.6290816664695740e-01 -1.0101640224456787e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 337 1.4996866229921579e-03</internalNodes>
          <leafValues>
            -8.4582194685935974e-02 2.4104814231395721e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 338 2.4677081964910030e-03</internalNodes>
          <leafValues>
            6.4706839621067047e-02 -2.5427734851837158e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 339 2.2778668999671936e-01</internalNodes>
          <leafValues>
            -4.6914871782064438e-02 3.5854488611221313e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 340 -3.8146324455738068e-02</internalNodes>
          <leafValues>
            1.5520854294300079e-01 -1.0261266678571701e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 341 -4.2756594717502594e-02</internalNodes>
          <leafValues>
            1.6326288878917694e-01 -1.1024125665426254e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 342 2.1350290626287460e-03</internalNodes>
          <leafValues>
            -8.9917473495006561e-02 1.6227318346500397e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 343 -1.4160098508000374e-03</internalNodes>
          <leafValues>
            1.3356846570968628e-01 -1.0574832558631897e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 344 -1.0577457956969738e-02</internalNodes>
          <leafValues>
            -6.6234987974166870e-01 2.0003188401460648e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 345 -2.2384967654943466e-02</internalNodes>
          <leafValues>
            3.1785234808921814e-01 -4.6964295208454132e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.4645937681198120e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 346 5.3048536181449890e-02</internalNodes>
          <leafValues>
            -1.9129867851734161e-01 4.3714517354965210e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 347 -6.0960523784160614e-02</internalNodes>
          <leafValues>
            3.6912226676940918e-01 -1.3238391280174255e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 -6.8843108601868153e-04</internalNodes>
          <leafValues>
            1.8023326992988586e-01 -2.5328078866004944e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 349 -9.0191279014106840e-05</internalNodes>
          <leafValues>
            -3.7402600049972534e-01 9.8381236195564270e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 350 6.1939153820276260e-03</internalNodes>
          <leafValues>
            -1.0621161013841629e-01 3.4985539317131042e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 351 -2.3855702602304518e-04</internalNodes>
          <leafValues>
            1.0627213865518570e-01 -2.3720282316207886e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 352 2.3439264297485352e-01</internalNodes>
          <leafValues>
            5.6632813066244125e-02 -4.8078116774559021e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 353 -1.3368293875828385e-03</internalNodes>
          <leafValues>
            2.8939497470855713e-01 -8.5338413715362549e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 354 -2.2114373277872801e-03</internalNodes>
          <leafValues>
            3.2794344425201416e-01 -6.4972706139087677e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 355 -2.4210810661315918e-03</internalNodes>
          <leafValues>
            -3.6667287349700928e-01 6.1130926012992859e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 356 1.3412239030003548e-02</internalNodes>
          <leafValues>
            -7.0217847824096680e-02 2.9019525647163391e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 357 -4.4968292117118835e-01</internalNodes>
          <leafValues>
            4.3503093719482422e-01 -5.5249162018299103e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 358 -2.5953485164791346e-03</internalNodes>
          <leafValues>
            1.7015220224857330e-01 -1.3727299869060516e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 359 -3.6051641218364239e-03</internalNodes>
          <leafValues>
            2.1643343567848206e-01 -1.3242986798286438e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 360 -3.4941300749778748e-02</internalNodes>
          <leafValues>
            -5.2869576215744019e-01 4.0597245097160339e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 361 9.3776490539312363e-03</internalNodes>
          <leafValues>
            4.7728046774864197e-02 -3.9241254329681396e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 362 -1.7076671123504639e-01</internalNodes>
          <leafValues>
            -7.8869152069091797e-01 2.5173410773277283e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 363 2.2088796831667423e-03</internalNodes>
          <leafValues>
            -1.0441140085458755e-01 1.9661881029605865e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 364 1.1345146596431732e-01</internalNodes>
          <leafValues>
            4.1082192212343216e-02 -4.9017757177352905e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 365 6.8760630674660206e-03</internalNodes>
          <leafValues>
            -8.8655903935432434e-02 2.5499197840690613e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 366 -1.3007309753447771e-03</internalNodes>
          <leafValues>
            1.9972580671310425e-01 -9.8946101963520050e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 367 1.2175593525171280e-02</internalNodes>
          <leafValues>
            -6.7011214792728424e-02 3.0426973104476929e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 368 6.4693301916122437e-02</internalNodes>
          <leafValues>
            4.0377665311098099e-02 -4.8153254389762878e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 369 6.5468628890812397e-03</internalNodes>
          <leafValues>
            -1.2089157849550247e-01 1.7643363773822784e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 370 6.2806472182273865e-02</internalNodes>
          <leafValues>
            3.6447778344154358e-02 -5.3324973583221436e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 371 1.8584921956062317e-02</internalNodes>
          <leafValues>
            2.9966771602630615e-02 -4.7299224138259888e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 372 2.5252052582800388e-03</internalNodes>
          <leafValues>
            -5.0017233937978745e-02 3.2475504279136658e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 373 -2.5084316730499268e-02</internalNodes>
          <leafValues>
            1.5348723530769348e-01 -1.0195887833833694e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 374 6.3399302959442139e-01</internalNodes>
          <leafValues>
            -4.0123548358678818e-02 4.9330249428749084e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 375 -2.4160293862223625e-02</internalNodes>
          <leafValues>
            -6.0732531547546387e-01 2.8936829417943954e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 376 -3.4887213259935379e-03</internalNodes>
          <leafValues>
            1.9516712427139282e-01 -8.3034329116344452e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 377 -3.6540521250572056e-05</internalNodes>
          <leafValues>
            9.8355554044246674e-02 -1.9513298571109772e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 378 1.6038650274276733e-01</internalNodes>
          <leafValues>
            4.1875991970300674e-02 -4.3685603141784668e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 379 8.3411902189254761e-02</internalNodes>
          <leafValues>
            2.1407859399914742e-02 -7.5467509031295776e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 380 2.5500599294900894e-03</internalNodes>
          <leafValues>
            -8.5868068039417267e-02 2.0557050406932831e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 381 1.2918407097458839e-02</internalNodes>
          <leafValues>
            2.8279496356844902e-02 -5.6898665428161621e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 382 -9.3755302950739861e-03</internalNodes>
          <leafValues>
            1.8018828332424164e-01 -9.5961868762969971e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 383 1.5043561870697886e-04</internalNodes>
          <leafValues>
            7.3759980499744415e-02 -2.1631863713264465e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 384 4.4198716059327126e-03</internalNodes>
          <leafValues>
            -9.1032549738883972e-02 1.7440468072891235e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 385 -9.5054443227127194e-04</internalNodes>
          <leafValues>
            2.1372468769550323e-01 -7.1270070970058441e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 386 2.3712305846856907e-05</internalNodes>
          <leafValues>
            -1.6551905870437622e-01 9.2535465955734253e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 387 -1.3030990958213806e-02</internalNodes>
          <leafValues>
            2.3725064098834991e-01 -6.2195513397455215e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 388 4.7932095825672150e-02</internalNodes>
          <leafValues>
            2.6118040084838867e-02 -5.5671304464340210e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 389 1.4254778623580933e-02</internalNodes>
          <leafValues>
            -6.2567040324211121e-02 2.4997776746749878e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 390 1.6802791506052017e-02</internalNodes>
          <leafValues>
            5.1965933293104172e-02 -3.0677866935729980e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 391 1.5359410317614675e-03</internalNodes>
          <leafValues>
            -1.7640492320060730e-01 9.8916284739971161e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 392 -1.6496591269969940e-02</internalNodes>
          <leafValues>
            2.8640338778495789e-01 -6.5740302205085754e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 393 1.7923437990248203e-03</internalNodes>
          <leafValues>
            -5.4297458380460739e-02 2.7584514021873474e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 394 -7.4326670728623867e-03</internalNodes>
          <leafValues>
            -3.2779088616371155e-01 4.8000536859035492e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 395 -1.7017577774822712e-03</internalNodes>
          <leafValues>
            1.3914898037910461e-01 -1.1544320732355118e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 396 3.9600107818841934e-02</internalNodes>
          <leafValues>
            3.1963471323251724e-02 -4.8263436555862427e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 397 -5.6216591037809849e-03</internalNodes>
          <leafValues>
            1.9306090474128723e-01 -7.5525201857089996e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 398 1.2412151321768761e-02</internalNodes>
          <leafValues>
            2.0277146250009537e-02 -7.3420268297195435e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 399 3.3009576797485352e-01</internalNodes>
          <leafValues>
            -3.5898871719837189e-02 4.1618037223815918e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 400 -6.9883942604064941e-01</internalNodes>
          <leafValues>
            -5.5979341268539429e-01 2.7700264006853104e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 401 4.1170329786837101e-03</internalNodes>
          <leafValues>
            8.0553404986858368e-02 -1.7224393784999847e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 402 2.6533827185630798e-02</internalNodes>
          <leafValues>
            -2.7853403240442276e-02 5.8265465497970581e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 403 -3.0775414779782295e-03</internalNodes>
          <leafValues>
            -2.2121532261371613e-01 7.9103663563728333e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 404 -3.3390680328011513e-03</internalNodes>
          <leafValues>
            3.4533166885375977e-01 -4.3957643210887909e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 405 -3.5668819327838719e-04</internalNodes>
          <leafValues>
            1.0628218203783035e-01 -1.4170350134372711e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.2581741809844971e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 406 2.3674510419368744e-02</internalNodes>
          <leafValues>
            -1.9403886795043945e-01 4.4008147716522217e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 407 -6.0516688972711563e-03</internalNodes>
          <leafValues>
            3.5057589411735535e-01 -1.6090558469295502e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 408 -4.7623220831155777e-02</internalNodes>
          <leafValues>
            3.4585800766944885e-01 -9.1688990592956543e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 409 6.0303332284092903e-03</internalNodes>
          <leafValues>
            -1.2271664291620255e-01 3.6318716406822205e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 410 -2.0587556064128876e-03</internalNodes>
          <leafValues>
            1.8833044171333313e-01 -1.8478435277938843e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 411 3.4528425894677639e-03</internalNodes>
          <leafValues>
            -8.4326550364494324e-02 3.3986693620681763e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 412 -6.9132503122091293e-03</internalNodes>
          <leafValues>
            1.4141020178794861e-01 -2.1019123494625092e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 413 2.8496382292360067e-03</internalNodes>
          <leafValues>
            -9.7120404243469238e-02 2.5118377804756165e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 414 -3.8633993826806545e-03</internalNodes>
          <leafValues>
            2.0716200768947601e-01 -1.4058715105056763e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 415 -4.0403692401014268e-04</internalNodes>
          <leafValues>
            1.0474322736263275e-01 -2.5462597608566284e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 416 -5.0974878831766546e-05</internalNodes>
          <leafValues>
            -2.4497921764850616e-01 9.9483489990234375e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 417 2.7609199285507202e-02</internalNodes>
          <leafValues>
            -6.9173052906990051e-02 3.5756051540374756e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 418 -2.1537761203944683e-03</internalNodes>
          <leafValues>
            2.0897793769836426e-01 -1.2334579974412918e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 419 1.9418112933635712e-02</internalNodes>
          <leafValues>
            5.5826462805271149e-02 -4.0181002020835876e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 420 4.0636811405420303e-02</internalNodes>
          <leafValues>
            3.1145405024290085e-02 -6.5321791172027588e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 421 -6.2494131270796061e-04</internalNodes>
          <leafValues>
            2.3078486323356628e-01 -9.6852533519268036e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 422 -6.3955690711736679e-04</internalNodes>
          <leafValues>
            1.6343331336975098e-01 -1.3411183655261993e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 423 -1.1535870144143701e-03</internalNodes>
          <leafValues>
            -3.8806989789009094e-01 5.3854614496231079e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 424 -1.0563766118139029e-03</internalNodes>
          <leafValues>
            2.5653791427612305e-01 -8.6124472320079803e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 425 3.9716738462448120e-01</internalNodes>
          <leafValues>
            -4.3400935828685760e-02 4.3843328952789307e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 426 3.9397068321704865e-02</internalNodes>
          <leafValues>
            4.3155945837497711e-02 -4.7384050488471985e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 427 5.9866402298212051e-02</internalNodes>
          <leafValues>
            1.8829084932804108e-02 -8.4094405174255371e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 428 -9.5215672627091408e-04</internalNodes>
          <leafValues>
            1.8519406020641327e-01 -1.0594559460878372e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 429 1.3205217197537422e-02</internalNodes>
          <leafValues>
            -8.2305192947387695e-02 2.6479685306549072e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 430 1.6443271189928055e-02</internalNodes>
          <leafValues>
            -4.9702282994985580e-02 4.1888529062271118e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 431 -7.3246797546744347e-03</internalNodes>
          <leafValues>
            2.3875297605991364e-01 -1.0440769791603088e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 432 -4.9371417844668031e-04</internalNodes>
          <leafValues>
            9.7823545336723328e-02 -1.7835007607936859e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 433 -2.8965850360691547e-03</internalNodes>
          <leafValues>
            1.7177020013332367e-01 -1.1497453600168228e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 434 -1.1908074375241995e-03</internalNodes>
          <leafValues>
            1.8452280759811401e-01 -9.7728028893470764e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 435 6.6836529970169067e-01</internalNodes>
          <leafValues>
            -4.4954292476177216e-02 4.0320909023284912e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 436 -1.6273935325443745e-03</internalNodes>
          <leafValues>
            1.2513937056064606e-01 -1.3079081475734711e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 437 -5.9037231840193272e-03</internalNodes>
          <leafValues>
            -2.7433586120605469e-01 6.2944523990154266e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 438 2.2394196130335331e-03</internalNodes>
          <leafValues>
            8.2267880439758301e-02 -2.2555154561996460e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 439 -8.8651813566684723e-03</internalNodes>
          <leafValues>
            1.8884874880313873e-01 -9.5029793679714203e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 440 1.4184199972078204e-03</internalNodes>
          <leafValues>
            -6.5806932747364044e-02 2.4161985516548157e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 441 4.3903343379497528e-02</internalNodes>
          <leafValues>
            -5.1516529172658920e-02 2.8526610136032104e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 442 2.3847635835409164e-02</internalNodes>
          <leafValues>
            3.4240521490573883e-02 -4.7320547699928284e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 443 -9.1476002708077431e-03</internalNodes>
          <leafValues>
            3.1220325827598572e-01 -5.8094531297683716e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 444 -1.2606497853994370e-02</internalNodes>
          <leafValues>
            -5.6056970357894897e-01 2.8452934697270393e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 445 4.1473885066807270e-03</internalNodes>
          <leafValues>
            -4.3457977473735809e-02 3.4436824917793274e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 446 -3.8002852350473404e-02</internalNodes>
          <leafValues>
            -5.1658099889755249e-01 2.8696971014142036e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 447 1.6663134098052979e-02</internalNodes>
          <leafValues>
            -9.4747349619865417e-02 1.5726406872272491e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 448 -7.6475582318380475e-04</internalNodes>
          <leafValues>
            1.4158214628696442e-01 -1.0376978665590286e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 449 4.7205638838931918e-04</internalNodes>
          <leafValues>
            7.5961969792842865e-02 -1.9809260964393616e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 450 -1.8237207084894180e-02</internalNodes>
          <leafValues>
            3.8483020663261414e-01 -3.9628505706787109e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 451 4.1070760926231742e-04</internalNodes>
          <leafValues>
            -1.8111728131771088e-01 8.9056201279163361e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 452 -9.8668131977319717e-04</internalNodes>
          <leafValues>
            1.5610340237617493e-01 -9.7035020589828491e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 453 1.8151435069739819e-03</internalNodes>
          <leafValues>
            3.5447414964437485e-02 -4.1128849983215332e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 454 -1.7478764057159424e-03</internalNodes>
          <leafValues>
            1.7375482618808746e-01 -8.5974350571632385e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 455 1.8475274555385113e-04</internalNodes>
          <leafValues>
            7.9968333244323730e-02 -2.2634509205818176e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 456 -7.0917725563049316e-02</internalNodes>
          <leafValues>
            -5.9347617626190186e-01 2.2091927006840706e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 457 1.2797072529792786e-01</internalNodes>
          <leafValues>
            2.0065391436219215e-02 -5.8839923143386841e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 458 2.7426616288721561e-03</internalNodes>
          <leafValues>
            -5.5997505784034729e-02 2.5049272179603577e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 459 -3.8305716589093208e-03</internalNodes>
          <leafValues>
            2.0059359073638916e-01 -6.7308925092220306e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 460 1.2154972180724144e-02</internalNodes>
          <leafValues>
            2.7303073555231094e-02 -5.2191996574401855e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 461 1.3034483417868614e-03</internalNodes>
          <leafValues>
            1.4737574756145477e-01 -8.8251926004886627e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 462 -2.8691248735412955e-04</internalNodes>
          <leafValues>
            1.1536792665719986e-01 -1.4313733577728271e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 459 5.0160349346697330e-03</internalNodes>
          <leafValues>
            -6.7652739584445953e-02 2.0328743755817413e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 463 2.4383123964071274e-02</internalNodes>
          <leafValues>
            3.8811895996332169e-02 -3.9731168746948242e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 464 -3.3145204186439514e-02</internalNodes>
          <leafValues>
            -8.1845575571060181e-01 1.3821751810610294e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.3455636501312256e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 465 4.8725735396146774e-03</internalNodes>
          <leafValues>
            -1.9498212635517120e-01 3.8803017139434814e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 466 -4.2598992586135864e-03</internalNodes>
          <leafValues>
            3.0598172545433044e-01 -1.4836086332798004e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 467 -2.5676626712083817e-02</internalNodes>
          <leafValues>
            3.6451438069343567e-01 -1.0794360190629959e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 468 5.0418889150023460e-03</internalNodes>
          <leafValues>
            -1.1388545483350754e-01 3.1951734423637390e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 469 -2.0257529104128480e-04</internalNodes>
          <leafValues>
            1.0995256155729294e-01 -3.1238010525703430e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 470 2.0827110856771469e-03</internalNodes>
          <leafValues>
            -8.1707552075386047e-02 3.4280791878700256e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 471 -5.7053053751587868e-04</internalNodes>
          <leafValues>
            1.4334794878959656e-01 -1.6624456644058228e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 472 -6.4273709431290627e-03</internalNodes>
          <leafValues>
            2.1128341555595398e-01 -1.1669808626174927e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 473 -3.4235569182783365e-03</internalNodes>
          <leafValues>
            2.4860762059688568e-01 -9.6092887222766876e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 474 -4.2144421604461968e-04</internalNodes>
          <leafValues>
            1.1986042559146881e-01 -2.0899403095245361e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 475 -3.1730404589325190e-03</internalNodes>
          <leafValues>
            3.0215072631835938e-01 -8.0808974802494049e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 476 -2.2544458508491516e-02</internalNodes>
          <leafValues>
            -5.5253702402114868e-01 4.7265443950891495e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 477 1.3500042259693146e-01</internalNodes>
          <leafValues>
            2.5311455130577087e-02 -7.9234355688095093e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 478 9.4537623226642609e-03</internalNodes>
          <leafValues>
            -5.6481737643480301e-02 4.2095923423767090e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 479 4.1277706623077393e-02</internalNodes>
          <leafValues>
            6.5174393355846405e-02 -3.4578064084053040e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 480 -4.0982994250953197e-03</internalNodes>
          <leafValues>
            3.0877721309661865e-01 -7.2934120893478394e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 481 -1.2792260386049747e-03</internalNodes>
          <leafValues>
            2.6317650079727173e-01 -7.8239001333713531e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 482 -2.3431938141584396e-02</internalNodes>
          <leafValues>
            1.8206679821014404e-01 -1.3392883539199829e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 483 -1.9064834341406822e-03</internalNodes>
          <leafValues>
            -3.0662679672241211e-01 6.6973932087421417e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 484 -6.5003121271729469e-03</internalNodes>
          <leafValues>
            2.2910220921039581e-01 -9.2434503138065338e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 485 -6.2303263694047928e-03</internalNodes>
          <leafValues>
            3.6218985915184021e-01 -5.4024264216423035e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 486 -2.6160070672631264e-02</internalNodes>
          <leafValues>
            -7.0829671621322632e-01 2.3971306160092354e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 487 1.5182065777480602e-02</internalNodes>
          <leafValues>
            -6.4732149243354797e-02 2.6246517896652222e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 488 -5.3476560860872269e-03</internalNodes>
          <leafValues>
            1.8301257491111755e-01 -1.1520080268383026e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 489 3.6293650045990944e-03</internalNodes>
          <leafValues>
            7.6716609299182892e-02 -2.1310111880302429e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 490 1.2306142598390579e-02</internalNodes>
          <leafValues>
            -7.1525238454341888e-02 2.4444012343883514e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 491 9.3307763338088989e-02</internalNodes>
          <leafValues>
            2.8379054740071297e-02 -6.2913632392883301e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 485 2.0300480537116528e-03</internalNodes>
          <leafValues>
            -7.7927134931087494e-02 2.1889849007129669e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 492 1.4840012416243553e-02</internalNodes>
          <leafValues>
            3.2363615930080414e-02 -4.9914124608039856e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 493 -2.5725578889250755e-03</internalNodes>
          <leafValues>
            1.8162651360034943e-01 -8.8745169341564178e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 494 -7.2181504219770432e-03</internalNodes>
          <leafValues>
            2.6943060755729675e-01 -5.4517768323421478e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 495 -9.1567188501358032e-03</internalNodes>
          <leafValues>
            -3.5275581479072571e-01 4.7594666481018066e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 496 -3.1495788134634495e-03</internalNodes>
          <leafValues>
            3.9945697784423828e-01 -4.4032629579305649e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 497 -5.9420578181743622e-02</internalNodes>
          <leafValues>
            -5.3644984960556030e-01 3.3362228423357010e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 498 1.2101906351745129e-02</internalNodes>
          <leafValues>
            2.6152251288294792e-02 -5.0749117136001587e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 499 -8.9422520250082016e-03</internalNodes>
          <leafValues>
            1.7358280718326569e-01 -8.7991870939731598e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 500 6.0591213405132294e-03</internalNodes>
          <leafValues>
            -5.7737380266189575e-02 2.5634911656379700e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 501 -2.2123716771602631e-02</internalNodes>
          <leafValues>
            1.3566540181636810e-01 -1.2891672551631927e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 502 -5.5715460330247879e-03</internalNodes>
          <leafValues>
            2.6253423094749451e-01 -6.7560449242591858e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 503 6.0972797870635986e-01</internalNodes>
          <leafValues>
            -4.4976931065320969e-02 3.6514484882354736e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 504 -9.3448255211114883e-03</internalNodes>
          <leafValues>
            -3.0382719635963440e-01 5.2943553775548935e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 505 1.1277555022388697e-03</internalNodes>
          <leafValues>
            5.6882087141275406e-02 -2.5032266974449158e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 506 -3.7231359630823135e-02</internalNodes>
          <leafValues>
            4.9357536435127258e-01 -3.3010616898536682e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 507 1.4735481142997742e-01</internalNodes>
          <leafValues>
            1.7976220697164536e-02 -8.9964747428894043e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 508 -6.0663069598376751e-04</internalNodes>
          <leafValues>
            1.7331376671791077e-01 -8.4493197500705719e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 509 -1.1643188772723079e-03</internalNodes>
          <leafValues>
            1.0669633746147156e-01 -1.4072889089584351e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 510 2.2263512946665287e-03</internalNodes>
          <leafValues>
            1.2009983509778976e-01 -1.1829609423875809e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 511 -1.7754156142473221e-03</internalNodes>
          <leafValues>
            1.7669090628623962e-01 -8.3480551838874817e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 512 7.1333907544612885e-03</internalNodes>
          <leafValues>
            3.4888431429862976e-02 -3.9429438114166260e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 513 2.4125285446643829e-02</internalNodes>
          <leafValues>
            -8.2757666707038879e-02 1.7439508438110352e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 514 -2.9683229513466358e-04</internalNodes>
          <leafValues>
            -2.4031206965446472e-01 7.8864812850952148e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 515 -1.9387625157833099e-02</internalNodes>
          <leafValues>
            1.6728606820106506e-01 -8.9338183403015137e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 516 -1.3027453096583486e-03</internalNodes>
          <leafValues>
            1.0139358788728714e-01 -1.6677854955196381e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 517 -6.4835562370717525e-03</internalNodes>
          <leafValues>
            2.2708742320537567e-01 -5.6821472942829132e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 518 8.9797526597976685e-02</internalNodes>
          <leafValues>
            2.3110331967473030e-02 -6.2423080205917358e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 519 -6.2445661751553416e-04</internalNodes>
          <leafValues>
            1.4970985054969788e-01 -9.1018244624137878e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 520 1.2139957398176193e-02</internalNodes>
          <leafValues>
            1.9824752584099770e-02 -6.6732865571975708e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 521 5.6434226036071777e-01</internalNodes>
          <leafValues>
            -2.4910541251301765e-02 5.7327216863632202e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 522 2.6403678581118584e-02</internalNodes>
          <leafValues>
            -6.7458488047122955e-02 1.8683935701847076e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 523 1.5002405270934105e-03</internalNodes>
          <leafValues>
            5.4952267557382584e-02 -2.7495509386062622e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.4219654798507690e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 524 7.3093906976282597e-03</internalNodes>
          <leafValues>
            -1.8473765254020691e-01 3.6278557777404785e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 525 -2.0780708640813828e-02</internalNodes>
          <leafValues>
            3.0869674682617188e-01 -1.8215063214302063e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 526 -5.4273390769958496e-01</internalNodes>
          <leafValues>
            5.2866858243942261e-01 -5.7948265224695206e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 527 1.6750894486904144e-02</internalNodes>
          <leafValues>
            -8.4568947553634644e-02 3.2285961508750916e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 528 5.5330223403871059e-04</internalNodes>
          <leafValues>
            -2.8997108340263367e-01 8.7200671434402466e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 529 1.9928200636059046e-03</internalNodes>
          <leafValues>
            7.0162542164325714e-02 -3.6083197593688965e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 530 -6.7522390745580196e-03</internalNodes>
          <leafValues>
            4.0574783086776733e-01 -6.0614299029111862e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 531 -1.5898663550615311e-03</internalNodes>
          <leafValues>
            2.8157380223274231e-01 -9.0031541883945465e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 532 3.1927595846354961e-03</internalNodes>
          <leafValues>
            -9.5390133559703827e-02 2.3850965499877930e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 -3.5360415931791067e-03</internalNodes>
          <leafValues>
            1.8799526989459991e-01 -1.1345113068819046e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 533 -1.7954160284716636e-04</internalNodes>
          <leafValues>
            -2.9655477404594421e-01 7.8684359788894653e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 534 1.8374209757894278e-03</internalNodes>
          <leafValues>
            -8.4489338099956512e-02 3.2511779665946960e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 535 -4.8667021095752716e-02</internalNodes>
          <leafValues>
            -5.4208630323410034e-01 3.7369623780250549e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 536 4.3866131454706192e-03</internalNodes>
          <leafValues>
            -5.2801020443439484e-02 3.7302666902542114e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 537 3.7642184644937515e-02</internalNodes>
          <leafValues>
            5.3320311009883881e-02 -3.7187927961349487e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 538 -1.3985550403594971e-01</internalNodes>
          <leafValues>
            -6.2091630697250366e-01 3.0004724860191345e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 539 1.6339367721229792e-03</internalNodes>
          <leafValues>
            -1.8296618759632111e-01 8.4700398147106171e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 540 -1.2705887202173471e-03</internalNodes>
          <leafValues>
            1.8385221064090729e-01 -1.0097064077854156e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 541 -1.7762565985321999e-03</internalNodes>
          <leafValues>
            1.3511623442173004e-01 -1.5685920417308807e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 542 4.4277904089540243e-04</internalNodes>
          <leafValues>
            -1.3190646469593048e-01 1.7893794178962708e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 543 -4.3214228004217148e-02</internalNodes>
          <leafValues>
            -5.0146853923797607e-01 3.0369456857442856e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 544 2.8230168391019106e-03</internalNodes>
          <leafValues>
            -6.7432872951030731e-02 2.5651746988296509e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 545 -5.0430819392204285e-03</internalNodes>
          <leafValues>
            2.4127456545829773e-01 -6.0430757701396942e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 546 -1.7632566392421722e-02</internalNodes>
          <leafValues>
            -4.1757979989051819e-01 3.9094489067792892e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 547 -1.0218280367553234e-03</internalNodes>
          <leafValues>
            1.4766232669353485e-01 -1.2278565764427185e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 548 4.5512258075177670e-03</internalNodes>
          <leafValues>
            -4.6180453151464462e-02 3.5463431477546692e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 549 -2.1187025122344494e-03</internalNodes>
          <leafValues>
            2.5206407904624939e-01 -5.8906752616167068e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 550 6.6064554266631603e-04</internalNodes>
          <leafValues>
            7.4040278792381287e-02 -1.9973914325237274e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 551 1.4390777796506882e-02</internalNodes>
          <leafValues>
            -5.4853942245244980e-02 2.7648851275444031e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 552 -4.5029558241367340e-02</internalNodes>
          <leafValues>
            -4.1899585723876953e-01 4.0502786636352539e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 553 -9.9888667464256287e-03</internalNodes>
          <leafValues>
            1.9390462338924408e-01 -8.4710814058780670e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 554 -1.5408400446176529e-02</internalNodes>
          <leafValues>
            2.2551605105400085e-01 -7.0825062692165375e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 555 5.4139781743288040e-02</internalNodes>
          <leafValues>
            3.1148545444011688e-02 -5.1103490591049194e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 556 3.5517400503158569e-01</internalNodes>
          <leafValues>
            -5.1354490220546722e-02 3.3028829097747803e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 557 5.0625372678041458e-03</internalNodes>
          <leafValues>
            -9.0019561350345612e-02 1.8920515477657318e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 558 4.2130306363105774e-02</internalNodes>
          <leafValues>
            1.7322538420557976e-02 -8.1574159860610962e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 559 -3.1599604990333319e-03</internalNodes>
          <leafValues>
            3.2473090291023254e-01 -4.7439932823181152e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 560 4.9192516598850489e-04</internalNodes>
          <leafValues>
            5.4301057010889053e-02 -2.6135075092315674e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 561 -2.3903474211692810e-03</internalNodes>
          <leafValues>
            1.4673280715942383e-01 -9.1510072350502014e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 562 -1.5707643702626228e-02</internalNodes>
          <leafValues>
            -4.2380002140998840e-01 3.1511023640632629e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 563 2.8677661903202534e-03</internalNodes>
          <leafValues>
            -5.1191750913858414e-02 2.7735874056816101e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 564 4.9418188631534576e-02</internalNodes>
          <leafValues>
            1.7908796668052673e-02 -7.7026635408401489e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 565 4.1977046057581902e-03</internalNodes>
          <leafValues>
            -6.0753121972084045e-02 2.2709970176219940e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 566 -1.4144575688987970e-03</internalNodes>
          <leafValues>
            1.6288858652114868e-01 -7.7722147107124329e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 567 -5.5508408695459366e-04</internalNodes>
          <leafValues>
            1.2806309759616852e-01 -1.1139448732137680e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 568 -2.9377808095887303e-04</internalNodes>
          <leafValues>
            7.1804635226726532e-02 -2.1893519163131714e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 569 7.5637586414813995e-02</internalNodes>
          <leafValues>
            1.5877740457653999e-02 -8.1955325603485107e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 570 3.7961718626320362e-03</internalNodes>
          <leafValues>
            -1.0329990833997726e-01 1.2859331071376801e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 571 3.5825137048959732e-02</internalNodes>
          <leafValues>
            2.0821563899517059e-02 -6.1911201477050781e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 572 -8.5044335573911667e-03</internalNodes>
          <leafValues>
            3.2986459136009216e-01 -4.1143059730529785e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 573 1.3246189057826996e-01</internalNodes>
          <leafValues>
            -3.3534202724695206e-02 3.8712435960769653e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 574 2.6265546679496765e-02</internalNodes>
          <leafValues>
            2.5369774550199509e-02 -5.2073192596435547e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 575 1.4919874956831336e-04</internalNodes>
          <leafValues>
            6.1933372169733047e-02 -1.8822212517261505e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 576 1.3610017485916615e-03</internalNodes>
          <leafValues>
            -7.8045085072517395e-02 1.6026717424392700e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 577 2.4704076349735260e-02</internalNodes>
          <leafValues>
            5.6865125894546509e-02 -2.2203436493873596e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 578 -1.7502710223197937e-02</internalNodes>
          <leafValues>
            7.5201553106307983e-01 -1.6796637326478958e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 579 -9.1388747096061707e-03</internalNodes>
          <leafValues>
            -5.7106572389602661e-01 2.2659160196781158e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 580 -3.7669290322810411e-03</internalNodes>
          <leafValues>
            1.4879542589187622e-01 -7.8328080475330353e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 581 5.2448883652687073e-03</internalNodes>
          <leafValues>
            -7.1285791695117950e-02 1.6832049190998077e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 582 -2.9891166836023331e-02</internalNodes>
          <leafValues>
            1.7422817647457123e-01 -6.4711391925811768e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.2691403627395630e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 583 5.4476059973239899e-02</internalNodes>
          <leafValues>
            -1.4491403102874756e-01 4.5859864354133606e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 584 2.1600617095828056e-02</internalNodes>
          <leafValues>
            -1.3502466678619385e-01 3.1768804788589478e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 585 3.0424718715948984e-05</internalNodes>
          <leafValues>
            1.1810009181499481e-01 -3.2354336977005005e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 586 2.7223086357116699e-01</internalNodes>
          <leafValues>
            -6.9158375263214111e-02 3.8332679867744446e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 587 -3.8607418537139893e-02</internalNodes>
          <leafValues>
            -6.0820853710174561e-01 4.5925371348857880e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 588 -1.8360794056206942e-03</internalNodes>
          <leafValues>
            1.3010774552822113e-01 -1.7877794802188873e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 589 7.0009799674153328e-03</internalNodes>
          <leafValues>
            -1.0374823957681656e-01 2.9080069065093994e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 590 3.1253136694431305e-02</internalNodes>
          <leafValues>
            4.5724771916866302e-02 -4.8056286573410034e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 591 2.8383298777043819e-03</internalNodes>
          <leafValues>
            -6.9577880203723907e-02 2.7939221262931824e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 592 -1.6013790154829621e-03</internalNodes>
          <leafValues>
            1.6295452415943146e-01 -1.4141812920570374e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 593 -3.5597709938883781e-03</internalNodes>
          <leafValues>
            1.9873085618019104e-01 -1.3356262445449829e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 594 9.0767756104469299e-02</internalNodes>
          <leafValues>
            3.9631810039281845e-02 -5.4020959138870239e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 595 2.3817424662411213e-03</internalNodes>
          <leafValues>
            -7.0605427026748657e-02 2.7370092272758484e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 596 1.3041442725807428e-03</internalNodes>
          <leafValues>
            -6.9809898734092712e-02 2.6551935076713562e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 597 2.6087001970154233e-05</internalNodes>
          <leafValues>
            -2.9056522250175476e-01 6.6465020179748535e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 598 2.9752382542937994e-03</internalNodes>
          <leafValues>
            -5.1012463867664337e-02 3.2779559493064880e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 599 3.6255379673093557e-03</internalNodes>
          <leafValues>
            -1.0133215039968491e-01 1.8719787895679474e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 600 4.7982978867366910e-04</internalNodes>
          <leafValues>
            5.8018572628498077e-02 -3.1438001990318298e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 601 4.3760031461715698e-02</internalNodes>
          <leafValues>
            2.2229811176657677e-02 -7.0436239242553711e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 304 -1.3831822201609612e-02</internalNodes>
          <leafValues>
            2.0689699053764343e-01 -7.8388951718807220e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 602 9.8324101418256760e-03</internalNodes>
          <leafValues>
            -6.6318258643150330e-02 2.2868868708610535e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 603 2.2162680979818106e-03</internalNodes>
          <leafValues>
            1.3331609964370728e-01 -1.2922509014606476e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 604 -1.3522848486900330e-02</internalNodes>
          <leafValues>
            -4.0930530428886414e-01 4.1618265211582184e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 605 -7.9659187793731689e-01</internalNodes>
          <leafValues>
            -7.1561980247497559e-01 2.1991629153490067e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 606 4.6809623017907143e-03</internalNodes>
          <leafValues>
            -5.8212742209434509e-02 2.7484905719757080e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 607 6.0344941448420286e-04</internalNodes>
          <leafValues>
            -1.5863803029060364e-01 9.8458014428615570e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 608 -7.7072426676750183e-02</internalNodes>
          <leafValues>
            -8.4297591447830200e-01 1.7689086496829987e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 609 1.1875922977924347e-01</internalNodes>
          <leafValues>
            1.8691806122660637e-02 -6.4658033847808838e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 2.0385596435517073e-03</internalNodes>
          <leafValues>
            -4.9908313900232315e-02 2.9664650559425354e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 610 3.9993156678974628e-03</internalNodes>
          <leafValues>
            1.5548802912235260e-01 -8.2280859351158142e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 611 -1.9973577582277358e-04</internalNodes>
          <leafValues>
            1.0024657845497131e-01 -1.8980444967746735e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 612 7.4931240081787109e-01</internalNodes>
          <leafValues>
            -2.7818370610475540e-02 5.2461206912994385e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 613 -1.1149587109684944e-02</internalNodes>
          <leafValues>
            3.7875783443450928e-01 -3.9170078933238983e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 614 -5.5898290127515793e-02</internalNodes>
          <leafValues>
            1.3954901695251465e-01 -1.1526054888963699e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 584 8.1900128861889243e-04</internalNodes>
          <leafValues>
            1.3724565505981445e-01 -1.2239917367696762e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 615 5.8529716730117798e-01</internalNodes>
          <leafValues>
            -3.0264157801866531e-02 5.5913352966308594e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 616 2.8542202198877931e-04</internalNodes>
          <leafValues>
            6.5914936363697052e-02 -2.2722534835338593e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 617 7.5442749075591564e-03</internalNodes>
          <leafValues>
            -3.8361102342605591e-02 3.9123091101646423e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 618 -2.6439793873578310e-03</internalNodes>
          <leafValues>
            -3.1114107370376587e-01 4.7172725200653076e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 619 2.0346073433756828e-03</internalNodes>
          <leafValues>
            -7.1135729551315308e-02 1.8328988552093506e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 620 -3.3547217026352882e-03</internalNodes>
          <leafValues>
            1.3327187299728394e-01 -1.1080545186996460e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 621 -2.2511977702379227e-02</internalNodes>
          <leafValues>
            5.0633692741394043e-01 -2.6130946353077888e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 622 -1.5388058498501778e-02</internalNodes>
          <leafValues>
            -4.2844778299331665e-01 3.3495139330625534e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 623 -1.5250445576384664e-03</internalNodes>
          <leafValues>
            1.5064980089664459e-01 -8.6698666214942932e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 624 1.5855506062507629e-02</internalNodes>
          <leafValues>
            -4.3392878025770187e-02 3.1797233223915100e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 625 3.9849028689786792e-04</internalNodes>
          <leafValues>
            -1.6536942124366760e-01 9.6765428781509399e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 626 8.3468127995729446e-03</internalNodes>
          <leafValues>
            2.2353287786245346e-02 -5.7350349426269531e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 627 -3.6925545427948236e-03</internalNodes>
          <leafValues>
            2.0863002538681030e-01 -6.4275018870830536e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 628 5.2386011928319931e-02</internalNodes>
          <leafValues>
            2.7697417885065079e-02 -4.7619837522506714e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 629 3.4608133137226105e-03</internalNodes>
          <leafValues>
            -3.3481057733297348e-02 4.1101315617561340e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 630 2.2294063121080399e-02</internalNodes>
          <leafValues>
            3.1263317912817001e-02 -4.7720211744308472e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 631 -1.1334113776683807e-02</internalNodes>
          <leafValues>
            6.3749521970748901e-01 -2.2025847807526588e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 632 -1.0009802877902985e-02</internalNodes>
          <leafValues>
            2.3920795321464539e-01 -4.7868780791759491e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 633 -1.3015296310186386e-02</internalNodes>
          <leafValues>
            -5.3999853134155273e-01 2.6107139885425568e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 633 6.9205430336296558e-03</internalNodes>
          <leafValues>
            3.4579634666442871e-02 -3.5055723786354065e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 634 2.9027988202869892e-03</internalNodes>
          <leafValues>
            -3.5997316241264343e-02 3.8134023547172546e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 635 9.2638819478452206e-04</internalNodes>
          <leafValues>
            5.4073251783847809e-02 -2.6864591240882874e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 636 -2.2736538201570511e-02</internalNodes>
          <leafValues>
            -6.8185555934906006e-01 1.6671173274517059e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 637 2.4097237735986710e-02</internalNodes>
          <leafValues>
            -7.5747221708297729e-02 1.8799491226673126e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 638 -1.2207811232656240e-04</internalNodes>
          <leafValues>
            1.7107760906219482e-01 -1.0218425095081329e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.1296788454055786e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 639 4.0158182382583618e-02</internalNodes>
          <leafValues>
            -2.0281115174293518e-01 4.5035618543624878e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 640 -3.8683578372001648e-02</internalNodes>
          <leafValues>
            4.9494782090187073e-01 -1.0614005476236343e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 641 4.7535877674818039e-03</internalNodes>
          <leafValues>
            -8.5845284163951874e-02 2.9419249296188354e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 642 -2.3553701117634773e-02</internalNodes>
          <leafValues>
            2.2172619402408600e-01 -1.4756238460540771e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 643 2.0452909171581268e-02</internalNodes>
          <leafValues>
            4.7923102974891663e-02 -5.9538614749908447e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 644 -2.7884831652045250e-03</internalNodes>
          <leafValues>
            2.1453553438186646e-01 -1.1878481507301331e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 645 3.8550640456378460e-03</internalNodes>
          <leafValues>
            -9.7199320793151855e-02 2.6277890801429749e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 646 1.7143622972071171e-03</internalNodes>
          <leafValues>
            -1.0115598887205124e-01 2.1729363501071930e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 647 -3.2746295910328627e-03</internalNodes>
          <leafValues>
            2.0060963928699493e-01 -1.1661190539598465e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 648 -1.2147189117968082e-02</internalNodes>
          <leafValues>
            -4.7415152192115784e-01 5.2070092409849167e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 649 -2.7534700930118561e-03</internalNodes>
          <leafValues>
            1.2043781578540802e-01 -1.6762915253639221e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 623 2.6675839908421040e-03</internalNodes>
          <leafValues>
            -8.5664160549640656e-02 2.3974929749965668e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 650 4.3712789192795753e-03</internalNodes>
          <leafValues>
            -7.3839232325553894e-02 3.4042870998382568e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 651 3.7682406604290009e-02</internalNodes>
          <leafValues>
            4.8719309270381927e-02 -4.4274073839187622e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 652 -1.3342764973640442e-01</internalNodes>
          <leafValues>
            4.3862551450729370e-01 -4.0847986936569214e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 653 -2.2301445715129375e-03</internalNodes>
          <leafValues>
            1.7134207487106323e-01 -1.1048644781112671e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 654 -1.6081545036286116e-03</internalNodes>
          <leafValues>
            -3.3702138066291809e-01 5.3017079830169678e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 655 -4.0519707836210728e-03</internalNodes>
          <leafValues>
            1.9368536770343781e-01 -9.3654461205005646e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 656 5.5279874801635742e-01</internalNodes>
          <leafValues>
            -4.4080633670091629e-02 4.6774977445602417e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 657 -6.6666339989751577e-04</internalNodes>
          <leafValues>
            1.4078269898891449e-01 -1.2958458065986633e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 658 -4.4137140503153205e-04</internalNodes>
          <leafValues>
            1.9146049022674561e-01 -8.3933189511299133e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 659 -9.3466124963015318e-04</internalNodes>
          <leafValues>
            1.7283859848976135e-01 -8.2550376653671265e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 660 -6.5333168022334576e-03</internalNodes>
          <leafValues>
            -3.6036100983619690e-01 4.3237935751676559e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 661 -1.1872609611600637e-03</internalNodes>
          <leafValues>
            1.5671300888061523e-01 -8.9641362428665161e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 662 -3.6684927181340754e-04</internalNodes>
          <leafValues>
            1.0615348070859909e-01 -1.7179065942764282e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 663 -1.0994309559464455e-02</internalNodes>
          <leafValues>
            1.9777025282382965e-01 -8.1811398267745972e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 664 1.4393669366836548e-01</internalNodes>
          <leafValues>
            3.1380306929349899e-02 -5.3899955749511719e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 665 -2.3307509720325470e-02</internalNodes>
          <leafValues>
            -4.0378528833389282e-01 3.4571487456560135e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 666 7.3513668030500412e-04</internalNodes>
          <leafValues>
            -7.8611992299556732e-02 1.9088648259639740e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 667 7.9552305396646261e-04</internalNodes>
          <leafValues>
            4.2504072189331055e-02 -3.5610905289649963e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 668 3.5454346798360348e-03</internalNodes>
          <leafValues>
            -6.8323612213134766e-02 2.1001455187797546e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 669 1.2084515392780304e-01</internalNodes>
          <leafValues>
            -2.5753688067197800e-02 5.5050641298294067e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 670 -7.5209885835647583e-04</internalNodes>
          <leafValues>
            1.7122545838356018e-01 -8.7133452296257019e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 671 4.3946194648742676e-01</internalNodes>
          <leafValues>
            -3.4125510603189468e-02 4.4577255845069885e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 672 -2.8309084882494062e-05</internalNodes>
          <leafValues>
            -2.3179417848587036e-01 7.3020704090595245e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 673 -8.8191527174785733e-04</internalNodes>
          <leafValues>
            1.7382645606994629e-01 -1.0358468443155289e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 674 3.4407044295221567e-03</internalNodes>
          <leafValues>
            -4.9718078225851059e-02 2.8426364064216614e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 675 -5.0619500689208508e-04</internalNodes>
          <leafValues>
            1.3542552292346954e-01 -9.4982720911502838e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 676 -1.2979037128388882e-03</internalNodes>
          <leafValues>
            2.3380985856056213e-01 -6.2972120940685272e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 677 8.4812641143798828e-03</internalNodes>
          <leafValues>
            3.7245839834213257e-02 -3.6259713768959045e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 678 2.7573373168706894e-02</internalNodes>
          <leafValues>
            1.6463134437799454e-02 -7.0772814750671387e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 679 2.4895617389120162e-04</internalNodes>
          <leafValues>
            6.2467195093631744e-02 -2.0846067368984222e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 680 4.4540640711784363e-01</internalNodes>
          <leafValues>
            -4.0445841848850250e-02 3.6919811367988586e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 681 4.1157803498208523e-03</internalNodes>
          <leafValues>
            1.3356985151767731e-01 -1.2176752090454102e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 682 -7.7855377458035946e-04</internalNodes>
          <leafValues>
            1.4736391603946686e-01 -9.2291250824928284e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 683 1.8873648950830102e-03</internalNodes>
          <leafValues>
            -1.1119043827056885e-01 1.3300135731697083e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 684 -3.8453247398138046e-03</internalNodes>
          <leafValues>
            1.5621013939380646e-01 -9.3369275331497192e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 685 -1.0652432218194008e-02</internalNodes>
          <leafValues>
            2.9584565758705139e-01 -4.3217893689870834e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 686 -2.3090217728167772e-03</internalNodes>
          <leafValues>
            2.6853257417678833e-01 -4.8934891819953918e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 687 -4.5444760471582413e-03</internalNodes>
          <leafValues>
            -4.1439884901046753e-01 3.1963821500539780e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 688 -6.0569168999791145e-03</internalNodes>
          <leafValues>
            2.6311534643173218e-01 -4.7514904290437698e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 689 -2.1727507933974266e-02</internalNodes>
          <leafValues>
            -5.2385377883911133e-01 2.9620012268424034e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 690 4.1178770363330841e-02</internalNodes>
          <leafValues>
            1.6912231221795082e-02 -6.5359783172607422e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 691 5.1313960552215576e-01</internalNodes>
          <leafValues>
            -3.2474998384714127e-02 4.0850105881690979e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 692 2.1269332617521286e-02</internalNodes>
          <leafValues>
            4.9188692122697830e-02 -2.7947556972503662e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 693 5.9483833611011505e-03</internalNodes>
          <leafValues>
            -4.6523533761501312e-02 2.8334155678749084e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 694 -1.3344950042665005e-02</internalNodes>
          <leafValues>
            -6.3043612241744995e-01 1.9533105194568634e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 695 4.2266264557838440e-02</internalNodes>
          <leafValues>
            -6.6853992640972137e-02 1.8003557622432709e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 696 -1.5045612119138241e-02</internalNodes>
          <leafValues>
            2.0580416917800903e-01 -7.0861972868442535e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 697 -2.7212738059461117e-03</internalNodes>
          <leafValues>
            -3.0456233024597168e-01 4.3098330497741699e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.4772988557815552e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 698 -6.8009423557668924e-04</internalNodes>
          <leafValues>
            1.3281947374343872e-01 -2.5737717747688293e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 699 -5.7965672016143799e-01</internalNodes>
          <leafValues>
            5.3931212425231934e-01 -6.9080531597137451e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 6.4278960227966309e-01</internalNodes>
          <leafValues>
            -5.2323430776596069e-02 6.0917007923126221e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 700 -2.9639653861522675e-02</internalNodes>
          <leafValues>
            3.2059770822525024e-01 -7.6682694256305695e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 701 4.6755885705351830e-05</internalNodes>
          <leafValues>
            1.1873888969421387e-01 -2.5638297200202942e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 307 1.4750263653695583e-03</internalNodes>
          <leafValues>
            6.7842304706573486e-02 -3.4259709715843201e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 702 1.3686702586710453e-03</internalNodes>
          <leafValues>
            -1.1480449140071869e-01 2.0458620786666870e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 703 -1.9872859120368958e-02</internalNodes>
          <leafValues>
            -4.7068384289741516e-01 5.3169738501310349e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 704 1.4757787575945258e-03</internalNodes>
          <leafValues>
            -9.2158675193786621e-02 2.2730235755443573e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 705 5.0429541617631912e-02</internalNodes>
          <leafValues>
            2.9456103220582008e-02 -7.0925819873809814e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 706 1.5841927379369736e-03</internalNodes>
          <leafValues>
            -6.3532978296279907e-02 3.3169659972190857e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 707 -3.7698387168347836e-03</internalNodes>
          <leafValues>
            -3.2196724414825439e-01 6.0248281806707382e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 708 -5.1251291297376156e-03</internalNodes>
          <leafValues>
            2.9122900962829590e-01 -6.9467037916183472e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 709 1.0518741328269243e-03</internalNodes>
          <leafValues>
            -6.6043764352798462e-02 2.5540581345558167e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 710 -1.4419194310903549e-02</internalNodes>
          <leafValues>
            2.4923352897167206e-01 -6.7543737590312958e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 711 -6.2699709087610245e-03</internalNodes>
          <leafValues>
            1.1383818835020065e-01 -1.9813463091850281e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 712 -2.7438546530902386e-03</internalNodes>
          <leafValues>
            1.5874525904655457e-01 -1.2772457301616669e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 713 1.6793712973594666e-02</internalNodes>
          <leafValues>
            5.7005070149898529e-02 -3.1381905078887939e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 714 1.7319429665803909e-02</internalNodes>
          <leafValues>
            -6.5801560878753662e-02 2.7548432350158691e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 715 -4.8158103600144386e-03</internalNodes>
          <leafValues>
            2.3140425980091095e-01 -7.4849002063274384e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 716 -2.7075270190834999e-04</internalNodes>
          <leafValues>
            8.5528865456581116e-02 -1.9777166843414307e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 717 -3.5668183118104935e-03</internalNodes>
          <leafValues>
            2.4859656393527985e-01 -6.1655528843402863e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 718 -1.7375044524669647e-02</internalNodes>
          <leafValues>
            -4.0406873822212219e-01 4.0112938731908798e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 719 -4.8365863040089607e-03</internalNodes>
          <leafValues>
            1.5128393471240997e-01 -9.9485173821449280e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 720 -6.5852599218487740e-03</internalNodes>
          <leafValues>
            3.0408313870429993e-01 -5.2905309945344925e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 721 2.0392827689647675e-02</internalNodes>
          <leafValues>
            2.6375999674201012e-02 -6.0599505901336670e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 722 -2.1890193223953247e-02</internalNodes>
          <leafValues>
            -7.1296244859695435e-01 1.6681896522641182e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 723 4.6635496616363525e-01</internalNodes>
          <leafValues>
            -2.5708058848977089e-02 6.3913714885711670e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 724 2.3904205299913883e-03</internalNodes>
          <leafValues>
            -1.0932065546512604e-01 1.4589448273181915e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 725 3.0545178800821304e-02</internalNodes>
          <leafValues>
            1.5747074037790298e-02 -8.6356371641159058e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 726 -9.7941304557025433e-04</internalNodes>
          <leafValues>
            1.1831765621900558e-01 -1.1637608706951141e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 727 -1.4926040545105934e-02</internalNodes>
          <leafValues>
            2.9340475797653198e-01 -5.3869873285293579e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 728 4.8935219645500183e-02</internalNodes>
          <leafValues>
            2.2066261619329453e-02 -7.4726110696792603e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 3.3001249539665878e-04</internalNodes>
          <leafValues>
            4.4676605612039566e-02 -2.9467919468879700e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 729 -3.4480588510632515e-04</internalNodes>
          <leafValues>
            1.7597313225269318e-01 -8.7483078241348267e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 730 2.8013747185468674e-02</internalNodes>
          <leafValues>
            2.1652773022651672e-02 -6.5044486522674561e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 731 7.5661200098693371e-03</internalNodes>
          <leafValues>
            -4.9028571695089340e-02 3.0091777443885803e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 732 -1.8333130283281207e-03</internalNodes>
          <leafValues>
            -3.6981984972953796e-01 3.8327358663082123e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 733 5.4089576005935669e-02</internalNodes>
          <leafValues>
            1.3685606420040131e-02 -8.3571964502334595e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 734 -6.1873774975538254e-03</internalNodes>
          <leafValues>
            1.6846004128456116e-01 -8.5036575794219971e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 735 1.5808992087841034e-02</internalNodes>
          <leafValues>
            2.2759500890970230e-02 -5.9445196390151978e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 736 7.4552586302161217e-03</internalNodes>
          <leafValues>
            -7.8496240079402924e-02 1.6983644664287567e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 737 -8.8189088273793459e-04</internalNodes>
          <leafValues>
            1.5924106538295746e-01 -9.6852228045463562e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 738 -1.0342184687033296e-03</internalNodes>
          <leafValues>
            1.0053804516792297e-01 -1.8012920022010803e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 739 -8.5445970296859741e-02</internalNodes>
          <leafValues>
            -7.3174285888671875e-01 1.8017686903476715e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 740 3.9445748552680016e-03</internalNodes>
          <leafValues>
            -5.6445319205522537e-02 2.4030703306198120e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 741 -2.2067655809223652e-03</internalNodes>
          <leafValues>
            2.3078404366970062e-01 -5.1050495356321335e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 742 2.8294080402702093e-03</internalNodes>
          <leafValues>
            2.5394799187779427e-02 -5.1954579353332520e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 743 -1.8497389554977417e-01</internalNodes>
          <leafValues>
            -7.9774385690689087e-01 1.3991987332701683e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 744 -6.5425341017544270e-03</internalNodes>
          <leafValues>
            2.9359996318817139e-01 -5.0169356167316437e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 745 6.5360974986106157e-04</internalNodes>
          <leafValues>
            4.9660105258226395e-02 -2.7521720528602600e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 746 -7.1766099426895380e-04</internalNodes>
          <leafValues>
            1.5581062436103821e-01 -7.9692229628562927e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 747 -2.3239976726472378e-03</internalNodes>
          <leafValues>
            -2.1825341880321503e-01 5.9814605861902237e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 748 7.7859510201960802e-04</internalNodes>
          <leafValues>
            -5.4701190441846848e-02 2.3383049666881561e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 749 2.5480180978775024e-02</internalNodes>
          <leafValues>
            1.8891461193561554e-02 -6.9932419061660767e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 750 -8.3939671516418457e-01</internalNodes>
          <leafValues>
            -5.1102608442306519e-01 2.0886678248643875e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 751 4.1238619014620781e-03</internalNodes>
          <leafValues>
            4.0473662316799164e-02 -2.7822178602218628e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 752 9.5989715191535652e-05</internalNodes>
          <leafValues>
            -1.7602650821208954e-01 6.8326599895954132e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 753 2.8262731432914734e-01</internalNodes>
          <leafValues>
            -3.8378048688173294e-02 2.9676061868667603e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 754 -2.3461021482944489e-03</internalNodes>
          <leafValues>
            1.5143409371376038e-01 -9.9004663527011871e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.4290913343429565e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 755 2.0713584497570992e-02</internalNodes>
          <leafValues>
            -1.6603726148605347e-01 2.9635542631149292e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 756 -4.3083213269710541e-02</internalNodes>
          <leafValues>
            4.0727701783180237e-01 -9.2417947947978973e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 757 4.5987418852746487e-03</internalNodes>
          <leafValues>
            -1.2972305715084076e-01 2.0692957937717438e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 758 -7.9290282726287842e-01</internalNodes>
          <leafValues>
            6.9753652811050415e-01 -4.4055733829736710e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 759 1.2498768046498299e-03</internalNodes>
          <leafValues>
            9.9248088896274567e-02 -2.4015590548515320e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 760 3.3985251188278198e-01</internalNodes>
          <leafValues>
            -4.8987418413162231e-02 4.5825147628784180e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 761 1.7858497798442841e-02</internalNodes>
          <leafValues>
            -3.9306633174419403e-02 5.0138193368911743e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 762 -2.6588303968310356e-02</internalNodes>
          <leafValues>
            -3.9373072981834412e-01 5.7121597230434418e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 763 -5.1167642232030630e-04</internalNodes>
          <leafValues>
            2.2711248695850372e-01 -1.0162770748138428e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 763 1.0753140086308122e-03</internalNodes>
          <leafValues>
            -8.7580040097236633e-02 2.3323242366313934e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 764 3.3798996359109879e-02</internalNodes>
          <leafValues>
            4.3836522847414017e-02 -4.4341698288917542e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 765 5.4846041166456416e-05</internalNodes>
          <leafValues>
            -2.3430873453617096e-01 7.6556928455829620e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 766 1.4448237605392933e-02</internalNodes>
          <leafValues>
            -6.0360513627529144e-02 3.1615138053894043e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 767 -8.7860114872455597e-03</internalNodes>
          <leafValues>
            2.3616078495979309e-01 -9.6253991127014160e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 768 -5.6523710489273071e-02</internalNodes>
          <leafValues>
            -7.1770608425140381e-01 2.5774179026484489e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 769 -1.0502449423074722e-01</internalNodes>
          <leafValues>
            -7.1584409475326538e-01 1.7912134528160095e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 770 -7.4546097312122583e-04</internalNodes>
          <leafValues>
            2.1580602228641510e-01 -7.9340867698192596e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 771 -3.8483604788780212e-02</internalNodes>
          <leafValues>
            -5.3372108936309814e-01 2.9132518917322159e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 772 3.1754135852679610e-04</internalNodes>
          <leafValues>
            8.2895338535308838e-02 -1.7107538878917694e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 773 -1.1667951941490173e-02</internalNodes>
          <leafValues>
            2.4226349592208862e-01 -6.8861208856105804e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 774 -1.0132990777492523e-02</internalNodes>
          <leafValues>
            -3.8024446368217468e-01 3.9329860359430313e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 775 -4.9738469533622265e-04</internalNodes>
          <leafValues>
            8.1138484179973602e-02 -1.8169364333152771e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 776 -3.2182978466153145e-03</internalNodes>
          <leafValues>
            1.5710069239139557e-01 -1.0187513381242752e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 777 1.5832718461751938e-02</internalNodes>
          <leafValues>
            -6.1506759375333786e-02 2.9346755146980286e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 778 -5.7927996385842562e-04</internalNodes>
          <leafValues>
            -2.1550716459751129e-01 7.4873656034469604e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 779 6.0651088133454323e-03</internalNodes>
          <leafValues>
            -4.4407714158296585e-02 3.4055456519126892e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 780 1.3062114827334881e-02</internalNodes>
          <leafValues>
            -4.6334408223628998e-02 3.0761668086051941e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 781 2.2449968382716179e-03</internalNodes>
          <leafValues>
            -7.7454872429370880e-02 1.8435336649417877e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 782 -2.0464483648538589e-02</internalNodes>
          <leafValues>
            -4.0991020202636719e-01 4.0333937853574753e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 783 1.3899723067879677e-02</internalNodes>
          <leafValues>
            1.3179382681846619e-01 -1.1600635200738907e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 784 -2.5929126422852278e-03</internalNodes>
          <leafValues>
            1.7637042701244354e-01 -1.0965868830680847e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 9.8503172397613525e-02</internalNodes>
          <leafValues>
            2.8397034853696823e-02 -5.6008350849151611e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 785 1.8467310583218932e-03</internalNodes>
          <leafValues>
            -5.9131477028131485e-02 2.4278807640075684e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 786 1.4125253073871136e-04</internalNodes>
          <leafValues>
            6.2731824815273285e-02 -2.3133975267410278e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 787 1.2187098618596792e-03</internalNodes>
          <leafValues>
            -1.0857916623353958e-01 1.2466890364885330e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 779 -5.7987207546830177e-03</internalNodes>
          <leafValues>
            3.3467543125152588e-01 -4.2602807283401489e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 788 -8.2183703780174255e-03</internalNodes>
          <leafValues>
            -3.5801845788955688e-01 3.8539763540029526e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 789 2.9631000012159348e-02</internalNodes>
          <leafValues>
            -2.2340867668390274e-02 6.6225981712341309e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 790 -4.7651591012254357e-04</internalNodes>
          <leafValues>
            1.6863915324211121e-01 -8.3863034844398499e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 791 8.2628745585680008e-03</internalNodes>
          <leafValues>
            2.3979913443326950e-02 -5.0276046991348267e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 792 7.5979962944984436e-02</internalNodes>
          <leafValues>
            2.5527011603116989e-02 -4.1081938147544861e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 793 -1.5286099910736084e-01</internalNodes>
          <leafValues>
            3.3594569563865662e-01 -3.7414591759443283e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 794 1.2797415256500244e-03</internalNodes>
          <leafValues>
            -9.0167321264743805e-02 1.3004302978515625e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 795 -2.2582145174965262e-04</internalNodes>
          <leafValues>
            1.0112337768077850e-01 -1.2641859054565430e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 796 -3.1342375278472900e-01</internalNodes>
          <leafValues>
            1.2473480403423309e-01 -1.0844419896602631e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 797 5.3270906209945679e-04</internalNodes>
          <leafValues>
            -4.9420133233070374e-02 3.0295246839523315e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 798 1.0327910073101521e-02</internalNodes>
          <leafValues>
            -3.6049686372280121e-02 3.4404319524765015e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 799 9.0138930827379227e-03</internalNodes>
          <leafValues>
            -4.6155840158462524e-02 2.6457303762435913e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 800 5.7998135685920715e-02</internalNodes>
          <leafValues>
            1.7980638891458511e-02 -7.1914565563201904e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 801 3.0273962020874023e-01</internalNodes>
          <leafValues>
            -4.5630138367414474e-02 2.7862101793289185e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 802 3.3701998181641102e-03</internalNodes>
          <leafValues>
            1.5442954003810883e-01 -8.3119399845600128e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 803 -9.0621341951191425e-04</internalNodes>
          <leafValues>
            -2.6694425940513611e-01 5.3024169057607651e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 804 1.2235700851306319e-03</internalNodes>
          <leafValues>
            4.6742010861635208e-02 -2.5626611709594727e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 805 -6.8895494937896729e-01</internalNodes>
          <leafValues>
            -6.7184013128280640e-01 1.8207509070634842e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 806 -2.0488346926867962e-03</internalNodes>
          <leafValues>
            2.4039289355278015e-01 -5.4389189928770065e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 796 5.3107684850692749e-01</internalNodes>
          <leafValues>
            -3.4255191683769226e-02 3.4218385815620422e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 807 -3.9058836409822106e-04</internalNodes>
          <leafValues>
            8.5943534970283508e-02 -1.3538955152034760e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 808 -5.2994601428508759e-03</internalNodes>
          <leafValues>
            2.2867169976234436e-01 -5.7245317846536636e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 809 1.8471488729119301e-03</internalNodes>
          <leafValues>
            1.1557602882385254e-01 -1.1051560193300247e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 810 -5.5767625570297241e-01</internalNodes>
          <leafValues>
            5.9162533283233643e-01 -2.2729516029357910e-02</leafValues></_></weakClassifiers></_></stages>
  <features>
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
          13 18 12 7 -1.</_>
        <_>
          19 18 6 7 2.</_></rects>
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
          17 7 8 7 -1.</_>
        <_>
          21 7 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 13 6 12 -1.</_>
        <_>
          12 17 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 1 14 -1.</_>
        <_>
          9 16 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 11 8 -1.</_>
        <_>
          6 21 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 20 24 -1.</_>
        <_>
          15 0 10 24 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 22 22 2 -1.</_>
        <_>
          14 22 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 4 11 -1.</_>
        <_>
          2 6 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 24 12 -1.</_>
        <_>
          9 14 8 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 9 3 -1.</_>
        <_>
          5 8 3 1 9.</_></rects>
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
          4 8 21 6 -1.</_>
        <_>
          11 10 7 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 8 6 -1.</_>
        <_>
          9 8 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 1 6 6 -1.</_>
        <_>
          21 1 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 12 15 -1.</_>
        <_>
          17 2 4 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 12 18 -1.</_>
        <_>
          10 6 4 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 8 7 -1.</_>
        <_>
          6 11 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 6 12 -1.</_>
        <_>
          11 4 2 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 3 5 12 -1.</_>
        <_>
          20 7 5 4 3.</_></rects>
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
          0 16 16 6 -1.</_>
        <_>
          0 19 16 3 2.</_></rects>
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
          2 0 22 1 -1.</_>
        <_>
          13 0 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 18 8 -1.</_>
        <_>
          6 0 6 8 3.</_></rects>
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
          1 4 10 20 -1.</_>
        <_>
          1 4 5 10 2.</_>
        <_>
          6 14 5 10 2.</_></rects>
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
          12 11 12 6 -1.</_>
        <_>
          16 13 4 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 24 2 -1.</_>
        <_>
          1 15 24 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 15 12 -1.</_>
        <_>
          6 9 5 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 13 24 -1.</_>
        <_>
          9 9 13 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 10 14 -1.</_>
        <_>
          14 9 5 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 15 20 10 -1.</_>
        <_>
          12 15 10 10 2.</_></rects>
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
          16 9 8 4 -1.</_>
        <_>
          20 9 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 11 10 -1.</_>
        <_>
          5 20 11 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 9 23 -1.</_>
        <_>
          16 2 3 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 8 7 -1.</_>
        <_>
          9 10 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 24 3 -1.</_>
        <_>
          8 11 8 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 12 2 -1.</_>
        <_>
          11 6 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 14 8 -1.</_>
        <_>
          12 15 7 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 8 4 4 -1.</_>
        <_>
          13 10 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 6 1 -1.</_>
        <_>
          9 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 20 6 -1.</_>
        <_>
          0 21 20 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 0 1 16 -1.</_>
        <_>
          24 8 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 9 7 -1.</_>
        <_>
          13 8 3 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 8 2 -1.</_>
        <_>
          9 13 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 5 2 -1.</_>
        <_>
          11 13 5 1 2.</_></rects>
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
          11 4 12 1 -1.</_>
        <_>
          17 4 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 24 3 -1.</_>
        <_>
          9 4 8 1 9.</_></rects>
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
          20 8 4 17 -1.</_>
        <_>
          22 8 2 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 21 16 3 -1.</_>
        <_>
          9 21 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 21 25 4 -1.</_>
        <_>
          0 23 25 2 2.</_></rects>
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
          3 9 20 16 -1.</_>
        <_>
          13 9 10 16 2.</_></rects>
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
          5 11 3 14 -1.</_>
        <_>
          5 18 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 12 2 -1.</_>
        <_>
          10 0 6 2 2.</_></rects>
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
          1 8 14 4 -1.</_>
        <_>
          1 10 14 2 2.</_></rects>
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
          8 10 12 15 -1.</_>
        <_>
          8 15 12 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 17 4 -1.</_>
        <_>
          0 21 17 2 2.</_></rects>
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
          1 6 8 10 -1.</_>
        <_>
          1 6 4 5 2.</_>
        <_>
          5 11 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 23 24 2 -1.</_>
        <_>
          13 23 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 16 24 -1.</_>
        <_>
          9 0 8 24 2.</_></rects>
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
          13 8 11 2 -1.</_>
        <_>
          13 9 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 12 2 -1.</_>
        <_>
          0 9 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 12 23 -1.</_>
        <_>
          5 1 4 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 9 3 -1.</_>
        <_>
          3 12 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 12 2 -1.</_>
        <_>
          0 13 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 1 8 -1.</_>
        <_>
          15 14 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 9 13 -1.</_>
        <_>
          14 8 3 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 9 19 -1.</_>
        <_>
          8 6 3 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 19 2 6 -1.</_>
        <_>
          7 22 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 0 6 18 -1.</_>
        <_>
          19 0 3 9 2.</_>
        <_>
          22 9 3 9 2.</_></rects>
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
          7 4 12 7 -1.</_>
        <_>
          11 4 4 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 14 22 -1.</_>
        <_>
          18 0 7 22 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 15 6 -1.</_>
        <_>
          1 19 15 3 2.</_></rects>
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
          5 1 16 2 -1.</_>
        <_>
          13 1 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 18 1 -1.</_>
        <_>
          6 5 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 6 1 -1.</_>
        <_>
          4 0 3 1 2.</_></rects>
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
          7 20 16 1 -1.</_>
        <_>
          15 20 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 21 24 -1.</_>
        <_>
          9 8 7 8 9.</_></rects>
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
          1 10 21 12 -1.</_>
        <_>
          8 14 7 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 9 9 -1.</_>
        <_>
          12 3 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 22 2 -1.</_>
        <_>
          1 2 11 1 2.</_>
        <_>
          12 3 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 16 3 -1.</_>
        <_>
          6 8 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 4 2 -1.</_>
        <_>
          3 14 2 2 2.</_></rects>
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
          6 4 18 6 -1.</_>
        <_>
          6 4 9 3 2.</_>
        <_>
          15 7 9 3 2.</_></rects>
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
          1 5 2 10 -1.</_>
        <_>
          1 10 2 5 2.</_></rects>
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
          10 9 8 2 -1.</_>
        <_>
          10 10 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 2 3 -1.</_>
        <_>
          6 8 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 21 3 3 -1.</_>
        <_>
          14 22 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 18 4 -1.</_>
        <_>
          5 11 9 2 2.</_>
        <_>
          14 13 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 16 6 -1.</_>
        <_>
          3 10 8 3 2.</_>
        <_>
          11 13 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 22 10 3 -1.</_>
        <_>
          20 22 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 14 1 -1.</_>
        <_>
          12 0 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 14 2 -1.</_>
        <_>
          5 6 7 1 2.</_>
        <_>
          12 7 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 9 3 16 -1.</_>
        <_>
          15 17 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 15 8 10 -1.</_>
        <_>
          11 20 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 21 16 3 -1.</_>
        <_>
          17 21 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 12 12 -1.</_>
        <_>
          4 15 12 4 3.</_></rects>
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
          13 2 12 10 -1.</_>
        <_>
          13 2 6 5 2.</_>
        <_>
          19 7 6 5 2.</_></rects>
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
          16 13 8 1 -1.</_>
        <_>
          20 13 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 3 15 -1.</_>
        <_>
          7 7 1 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 12 15 -1.</_>
        <_>
          16 13 4 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 18 21 -1.</_>
        <_>
          9 11 6 7 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 14 3 -1.</_>
        <_>
          18 1 7 3 2.</_></rects>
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
          11 7 14 8 -1.</_>
        <_>
          11 7 7 4 2.</_>
        <_>
          18 11 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 10 15 -1.</_>
        <_>
          12 5 5 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 16 13 4 -1.</_>
        <_>
          5 18 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 10 15 -1.</_>
        <_>
          13 5 5 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 3 10 -1.</_>
        <_>
          6 17 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 10 3 -1.</_>
        <_>
          5 10 5 3 2.</_></rects>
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
          8 8 9 3 -1.</_>
        <_>
          8 9 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 12 13 -1.</_>
        <_>
          7 2 4 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 12 17 -1.</_>
        <_>
          7 8 4 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 14 6 -1.</_>
        <_>
          4 2 7 3 2.</_>
        <_>
          11 5 7 3 2.</_></rects>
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
          5 13 14 12 -1.</_>
        <_>
          5 17 14 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 15 18 -1.</_>
        <_>
          15 6 5 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 9 13 -1.</_>
        <_>
          15 7 3 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 19 19 6 -1.</_>
        <_>
          6 22 19 3 2.</_></rects>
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
          10 10 6 3 -1.</_>
        <_>
          10 11 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 24 8 1 -1.</_>
        <_>
          15 24 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 12 12 -1.</_>
        <_>
          6 13 6 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 21 21 2 -1.</_>
        <_>
          10 21 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 6 5 4 -1.</_>
        <_>
          17 8 5 2 2.</_></rects>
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
          17 22 8 2 -1.</_>
        <_>
          21 22 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 24 20 1 -1.</_>
        <_>
          12 24 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 15 23 -1.</_>
        <_>
          11 1 5 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 12 5 -1.</_>
        <_>
          9 5 4 5 3.</_></rects>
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
          11 12 10 2 -1.</_>
        <_>
          11 13 10 1 2.</_></rects>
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
          6 0 8 3 -1.</_>
        <_>
          10 0 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 11 6 2 -1.</_>
        <_>
          13 12 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 15 22 -1.</_>
        <_>
          4 13 15 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 21 4 -1.</_>
        <_>
          1 16 21 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 12 6 -1.</_>
        <_>
          13 1 6 3 2.</_>
        <_>
          19 4 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 19 2 -1.</_>
        <_>
          6 9 19 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 4 14 -1.</_>
        <_>
          15 5 2 7 2.</_>
        <_>
          17 12 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 3 11 -1.</_>
        <_>
          7 2 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 10 4 -1.</_>
        <_>
          3 11 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 18 4 3 -1.</_>
        <_>
          23 18 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 12 3 -1.</_>
        <_>
          4 14 12 1 3.</_></rects>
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
          10 0 11 15 -1.</_>
        <_>
          10 5 11 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 7 8 -1.</_>
        <_>
          8 21 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 17 15 2 -1.</_>
        <_>
          1 18 15 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 8 11 -1.</_>
        <_>
          16 10 4 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 7 12 -1.</_>
        <_>
          6 15 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 6 12 11 -1.</_>
        <_>
          19 6 6 11 2.</_></rects>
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
          3 0 19 24 -1.</_>
        <_>
          3 8 19 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 13 10 -1.</_>
        <_>
          6 20 13 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 13 15 -1.</_>
        <_>
          3 15 13 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 10 6 -1.</_>
        <_>
          5 7 10 2 3.</_></rects>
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
          12 9 6 16 -1.</_>
        <_>
          12 17 6 8 2.</_></rects>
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
          5 5 7 6 -1.</_>
        <_>
          5 7 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 22 22 -1.</_>
        <_>
          14 2 11 22 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 12 22 -1.</_>
        <_>
          15 3 6 22 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 5 6 -1.</_>
        <_>
          11 9 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 10 3 -1.</_>
        <_>
          6 14 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 24 6 -1.</_>
        <_>
          8 8 8 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 6 9 -1.</_>
        <_>
          3 8 3 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 9 24 -1.</_>
        <_>
          3 0 3 24 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 9 6 -1.</_>
        <_>
          7 5 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 15 18 -1.</_>
        <_>
          6 13 5 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 23 21 -1.</_>
        <_>
          1 11 23 7 3.</_></rects>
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
          14 13 2 3 -1.</_>
        <_>
          14 14 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 12 14 -1.</_>
        <_>
          8 8 4 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 14 16 -1.</_>
        <_>
          0 7 7 8 2.</_>
        <_>
          7 15 7 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 24 9 -1.</_>
        <_>
          8 10 8 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 12 13 -1.</_>
        <_>
          9 7 4 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 9 9 -1.</_>
        <_>
          19 7 3 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 24 6 -1.</_>
        <_>
          9 2 8 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 12 3 -1.</_>
        <_>
          19 1 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 13 12 -1.</_>
        <_>
          10 16 13 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 15 10 4 -1.</_>
        <_>
          7 15 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 15 3 6 -1.</_>
        <_>
          20 18 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 18 2 -1.</_>
        <_>
          4 3 9 1 2.</_>
        <_>
          13 4 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 23 14 2 -1.</_>
        <_>
          18 23 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 18 2 -1.</_>
        <_>
          6 4 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 4 14 -1.</_>
        <_>
          9 2 2 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 14 2 -1.</_>
        <_>
          10 0 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 3 3 -1.</_>
        <_>
          15 13 3 1 3.</_></rects>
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
          1 0 19 4 -1.</_>
        <_>
          1 2 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 19 19 4 -1.</_>
        <_>
          4 21 19 2 2.</_></rects>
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
          4 8 4 9 -1.</_>
        <_>
          4 11 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 4 6 21 -1.</_>
        <_>
          17 4 2 21 3.</_></rects>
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
          15 15 6 7 -1.</_>
        <_>
          18 15 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 6 14 -1.</_>
        <_>
          7 1 2 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 9 9 2 -1.</_>
        <_>
          13 10 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 22 24 1 -1.</_>
        <_>
          12 22 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 22 20 1 -1.</_>
        <_>
          15 22 10 1 2.</_></rects>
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
          0 14 6 3 -1.</_>
        <_>
          3 14 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 1 2 -1.</_>
        <_>
          11 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 21 8 2 -1.</_>
        <_>
          12 22 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 21 15 -1.</_>
        <_>
          10 13 7 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 24 4 -1.</_>
        <_>
          0 7 24 2 2.</_></rects>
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
          9 9 5 14 -1.</_>
        <_>
          9 16 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 8 11 -1.</_>
        <_>
          4 3 4 11 2.</_></rects>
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
          9 6 3 6 -1.</_>
        <_>
          9 9 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 21 20 3 -1.</_>
        <_>
          15 21 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 21 16 4 -1.</_>
        <_>
          11 21 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 21 12 4 -1.</_>
        <_>
          8 23 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 12 10 -1.</_>
        <_>
          5 3 4 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 13 15 -1.</_>
        <_>
          4 15 13 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 22 4 -1.</_>
        <_>
          0 20 22 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 17 12 -1.</_>
        <_>
          8 9 17 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 12 17 -1.</_>
        <_>
          14 5 6 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 11 2 -1.</_>
        <_>
          9 9 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 12 12 -1.</_>
        <_>
          12 7 6 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 15 9 -1.</_>
        <_>
          13 14 5 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 6 9 -1.</_>
        <_>
          9 14 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 12 8 -1.</_>
        <_>
          12 1 4 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 15 6 -1.</_>
        <_>
          9 9 15 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 6 2 -1.</_>
        <_>
          15 8 6 1 2.</_></rects>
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
          4 10 17 2 -1.</_>
        <_>
          4 11 17 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 3 15 -1.</_>
        <_>
          0 5 3 5 3.</_></rects>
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
          13 19 6 4 -1.</_>
        <_>
          13 21 6 2 2.</_></rects>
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
          0 9 24 9 -1.</_>
        <_>
          8 12 8 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 12 14 -1.</_>
        <_>
          18 3 6 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 14 24 -1.</_>
        <_>
          11 13 14 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 8 9 -1.</_>
        <_>
          3 14 8 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 15 15 -1.</_>
        <_>
          14 10 5 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 6 21 -1.</_>
        <_>
          6 3 2 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 18 4 -1.</_>
        <_>
          6 7 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 12 18 -1.</_>
        <_>
          1 4 6 9 2.</_>
        <_>
          7 13 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 10 20 -1.</_>
        <_>
          1 2 5 10 2.</_>
        <_>
          6 12 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 9 25 -1.</_>
        <_>
          11 0 3 25 3.</_></rects>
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
          5 14 20 4 -1.</_>
        <_>
          5 16 20 2 2.</_></rects>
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
          6 3 12 4 -1.</_>
        <_>
          6 3 6 2 2.</_>
        <_>
          12 5 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 8 3 -1.</_>
        <_>
          8 5 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 12 10 -1.</_>
        <_>
          17 3 4 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 10 6 -1.</_>
        <_>
          9 17 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 24 6 1 -1.</_>
        <_>
          17 24 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 16 14 4 -1.</_>
        <_>
          3 18 14 2 2.</_></rects>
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
          8 14 1 6 -1.</_>
        <_>
          8 16 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 15 12 7 -1.</_>
        <_>
          15 15 4 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 17 12 8 -1.</_>
        <_>
          4 21 12 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 10 14 -1.</_>
        <_>
          15 0 5 7 2.</_>
        <_>
          20 7 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 19 14 6 -1.</_>
        <_>
          10 19 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 21 20 3 -1.</_>
        <_>
          12 21 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 12 12 -1.</_>
        <_>
          3 1 6 6 2.</_>
        <_>
          9 7 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 14 10 -1.</_>
        <_>
          0 4 7 5 2.</_>
        <_>
          7 9 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 13 6 8 -1.</_>
        <_>
          20 13 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 1 3 -1.</_>
        <_>
          14 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 18 9 -1.</_>
        <_>
          10 6 6 3 9.</_></rects>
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
          8 8 9 3 -1.</_>
        <_>
          11 8 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 7 16 -1.</_>
        <_>
          9 16 7 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 9 12 -1.</_>
        <_>
          9 17 9 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 17 16 6 -1.</_>
        <_>
          17 17 8 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 22 16 2 -1.</_>
        <_>
          8 22 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 5 14 -1.</_>
        <_>
          4 17 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 15 7 8 -1.</_>
        <_>
          8 19 7 4 2.</_></rects>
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
          0 6 10 6 -1.</_>
        <_>
          0 6 5 3 2.</_>
        <_>
          5 9 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 15 13 -1.</_>
        <_>
          9 3 5 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 12 20 -1.</_>
        <_>
          9 5 4 20 3.</_></rects>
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
          19 0 6 24 -1.</_>
        <_>
          19 8 6 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 10 12 -1.</_>
        <_>
          11 16 10 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 18 20 -1.</_>
        <_>
          6 11 18 10 2.</_></rects>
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
          9 8 15 12 -1.</_>
        <_>
          14 12 5 4 9.</_></rects>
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
          0 0 14 2 -1.</_>
        <_>
          7 0 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 13 2 -1.</_>
        <_>
          5 8 13 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 22 18 2 -1.</_>
        <_>
          15 22 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 10 2 -1.</_>
        <_>
          0 11 10 1 2.</_></rects>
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
          12 7 8 16 -1.</_>
        <_>
          16 7 4 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 8 20 -1.</_>
        <_>
          1 0 4 10 2.</_>
        <_>
          5 10 4 10 2.</_></rects>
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
          16 3 6 17 -1.</_>
        <_>
          18 3 2 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 12 10 -1.</_>
        <_>
          13 1 6 5 2.</_>
        <_>
          19 6 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 10 4 -1.</_>
        <_>
          14 4 5 2 2.</_>
        <_>
          19 6 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 23 18 2 -1.</_>
        <_>
          13 23 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 14 6 -1.</_>
        <_>
          11 13 7 3 2.</_>
        <_>
          18 16 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 9 13 -1.</_>
        <_>
          9 7 3 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 18 8 6 -1.</_>
        <_>
          9 21 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 15 12 -1.</_>
        <_>
          7 14 5 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 12 4 -1.</_>
        <_>
          8 19 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 14 10 -1.</_>
        <_>
          7 0 7 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 18 12 4 -1.</_>
        <_>
          11 18 6 4 2.</_></rects>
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
          9 15 10 3 -1.</_>
        <_>
          9 16 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 6 5 -1.</_>
        <_>
          14 11 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 17 2 -1.</_>
        <_>
          5 11 17 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 23 22 -1.</_>
        <_>
          2 12 23 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 18 12 -1.</_>
        <_>
          10 16 6 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 6 6 -1.</_>
        <_>
          3 15 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 3 14 -1.</_>
        <_>
          0 14 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 9 12 -1.</_>
        <_>
          12 4 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 9 2 -1.</_>
        <_>
          7 13 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 12 19 -1.</_>
        <_>
          13 2 4 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 22 6 -1.</_>
        <_>
          0 2 11 3 2.</_>
        <_>
          11 5 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 21 18 -1.</_>
        <_>
          3 13 21 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 7 1 8 -1.</_>
        <_>
          20 11 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 4 19 -1.</_>
        <_>
          19 5 2 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 18 15 -1.</_>
        <_>
          9 15 6 5 9.</_></rects>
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
          6 6 19 14 -1.</_>
        <_>
          6 13 19 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 4 9 -1.</_>
        <_>
          5 9 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 16 6 -1.</_>
        <_>
          9 9 16 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 3 20 -1.</_>
        <_>
          7 4 1 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 18 3 -1.</_>
        <_>
          6 16 6 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 9 18 -1.</_>
        <_>
          6 16 9 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 15 14 -1.</_>
        <_>
          5 17 15 7 2.</_></rects>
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
          0 24 10 1 -1.</_>
        <_>
          5 24 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 11 7 6 -1.</_>
        <_>
          17 14 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 21 15 4 -1.</_>
        <_>
          7 23 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 22 23 -1.</_>
        <_>
          11 0 11 23 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 3 3 -1.</_>
        <_>
          3 10 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 5 3 -1.</_>
        <_>
          9 16 5 1 3.</_></rects>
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
          15 6 8 6 -1.</_>
        <_>
          15 9 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 15 24 -1.</_>
        <_>
          6 9 15 8 3.</_></rects>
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
          2 10 16 12 -1.</_>
        <_>
          2 14 16 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 10 10 -1.</_>
        <_>
          10 5 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 8 12 -1.</_>
        <_>
          15 12 4 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 5 20 -1.</_>
        <_>
          1 14 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 20 4 -1.</_>
        <_>
          4 10 10 2 2.</_>
        <_>
          14 12 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 16 24 -1.</_>
        <_>
          9 0 8 12 2.</_>
        <_>
          17 12 8 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 16 6 -1.</_>
        <_>
          9 3 8 3 2.</_>
        <_>
          17 6 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 9 4 -1.</_>
        <_>
          0 15 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 8 6 -1.</_>
        <_>
          4 14 8 3 2.</_></rects>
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
          1 1 6 12 -1.</_>
        <_>
          4 1 3 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 9 21 -1.</_>
        <_>
          3 0 3 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 17 12 8 -1.</_>
        <_>
          11 17 4 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 9 2 -1.</_>
        <_>
          5 7 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 23 15 -1.</_>
        <_>
          1 12 23 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 24 21 -1.</_>
        <_>
          8 11 8 7 9.</_></rects>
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
          2 14 15 9 -1.</_>
        <_>
          7 17 5 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 19 8 4 -1.</_>
        <_>
          1 21 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 7 24 -1.</_>
        <_>
          18 8 7 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 15 14 -1.</_>
        <_>
          14 11 5 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 16 4 -1.</_>
        <_>
          3 6 8 2 2.</_>
        <_>
          11 8 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 6 9 -1.</_>
        <_>
          12 3 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 12 20 -1.</_>
        <_>
          13 0 6 10 2.</_>
        <_>
          19 10 6 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 24 8 1 -1.</_>
        <_>
          17 24 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 16 8 -1.</_>
        <_>
          9 6 8 4 2.</_>
        <_>
          17 10 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 4 3 -1.</_>
        <_>
          9 7 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 2 5 -1.</_>
        <_>
          1 19 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 14 12 -1.</_>
        <_>
          11 17 14 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 9 17 -1.</_>
        <_>
          6 1 3 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 16 8 -1.</_>
        <_>
          3 0 8 4 2.</_>
        <_>
          11 4 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 10 17 -1.</_>
        <_>
          14 8 5 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 8 6 -1.</_>
        <_>
          4 16 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 13 21 3 -1.</_>
        <_>
          8 14 7 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 8 2 -1.</_>
        <_>
          8 10 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 8 6 -1.</_>
        <_>
          14 13 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 8 9 -1.</_>
        <_>
          7 10 8 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 10 12 -1.</_>
        <_>
          13 4 5 6 2.</_>
        <_>
          18 10 5 6 2.</_></rects>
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
          21 1 3 6 -1.</_>
        <_>
          22 1 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 18 15 -1.</_>
        <_>
          11 5 6 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 25 18 -1.</_>
        <_>
          0 11 25 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 12 12 -1.</_>
        <_>
          13 13 6 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 19 10 6 -1.</_>
        <_>
          2 22 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 17 20 8 -1.</_>
        <_>
          10 17 10 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 8 2 -1.</_>
        <_>
          5 13 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 18 3 6 -1.</_>
        <_>
          10 21 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 4 18 -1.</_>
        <_>
          11 16 4 9 2.</_></rects>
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
          9 10 9 14 -1.</_>
        <_>
          9 17 9 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 11 2 12 -1.</_>
        <_>
          18 17 2 6 2.</_></rects>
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
          4 7 6 4 -1.</_>
        <_>
          4 9 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 14 -1.</_>
        <_>
          0 7 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 2 9 -1.</_>
        <_>
          12 13 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 10 18 -1.</_>
        <_>
          0 13 10 6 3.</_></rects>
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
          3 1 12 1 -1.</_>
        <_>
          9 1 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 8 8 -1.</_>
        <_>
          15 9 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 12 6 -1.</_>
        <_>
          5 11 4 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 10 19 -1.</_>
        <_>
          16 6 5 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 12 15 -1.</_>
        <_>
          9 10 4 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 6 2 -1.</_>
        <_>
          13 13 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 6 6 -1.</_>
        <_>
          1 9 6 2 3.</_></rects>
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
          2 11 8 2 -1.</_>
        <_>
          2 12 8 1 2.</_></rects>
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
          1 4 9 19 -1.</_>
        <_>
          4 4 3 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 9 21 -1.</_>
        <_>
          14 0 3 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 9 12 -1.</_>
        <_>
          14 16 9 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 6 12 -1.</_>
        <_>
          9 16 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 9 6 -1.</_>
        <_>
          8 6 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 9 4 -1.</_>
        <_>
          4 5 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 16 4 9 -1.</_>
        <_>
          23 16 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 17 4 -1.</_>
        <_>
          8 8 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 18 15 -1.</_>
        <_>
          2 15 18 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 24 24 -1.</_>
        <_>
          1 12 24 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 16 6 8 -1.</_>
        <_>
          9 20 6 4 2.</_></rects>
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
          1 0 22 1 -1.</_>
        <_>
          12 0 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 20 10 -1.</_>
        <_>
          1 3 10 5 2.</_>
        <_>
          11 8 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 11 2 -1.</_>
        <_>
          11 8 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 9 12 -1.</_>
        <_>
          5 19 9 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 8 14 -1.</_>
        <_>
          8 4 4 7 2.</_>
        <_>
          12 11 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 18 4 -1.</_>
        <_>
          2 2 9 2 2.</_>
        <_>
          11 4 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 12 3 -1.</_>
        <_>
          11 13 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 4 3 -1.</_>
        <_>
          7 15 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 0 4 24 -1.</_>
        <_>
          23 0 2 24 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 14 8 -1.</_>
        <_>
          7 4 7 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 7 6 -1.</_>
        <_>
          11 10 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 22 18 1 -1.</_>
        <_>
          14 22 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 24 1 -1.</_>
        <_>
          8 4 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 8 2 -1.</_>
        <_>
          4 0 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 18 3 -1.</_>
        <_>
          6 8 6 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 6 1 -1.</_>
        <_>
          13 12 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 12 12 -1.</_>
        <_>
          5 17 12 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 18 22 6 -1.</_>
        <_>
          2 21 22 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 20 8 -1.</_>
        <_>
          2 7 10 4 2.</_>
        <_>
          12 11 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 4 24 -1.</_>
        <_>
          1 8 4 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 5 4 -1.</_>
        <_>
          17 7 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 6 12 -1.</_>
        <_>
          0 3 3 6 2.</_>
        <_>
          3 9 3 6 2.</_></rects>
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
          5 11 18 9 -1.</_>
        <_>
          11 14 6 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 14 2 10 -1.</_>
        <_>
          22 14 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 6 20 -1.</_>
        <_>
          2 2 2 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 4 18 -1.</_>
        <_>
          3 0 2 9 2.</_>
        <_>
          5 9 2 9 2.</_></rects>
      <tilted>0</tilted></_>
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
          21 7 4 11 -1.</_>
        <_>
          23 7 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 20 12 -1.</_>
        <_>
          3 16 20 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 2 10 -1.</_>
        <_>
          4 15 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 20 8 4 -1.</_>
        <_>
          21 20 4 4 2.</_></rects>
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
          13 17 11 4 -1.</_>
        <_>
          13 19 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 18 9 -1.</_>
        <_>
          12 12 6 3 9.</_></rects>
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
          11 19 5 6 -1.</_>
        <_>
          11 22 5 3 2.</_></rects>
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
          7 4 8 14 -1.</_>
        <_>
          11 4 4 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 18 11 -1.</_>
        <_>
          10 0 6 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 9 4 -1.</_>
        <_>
          2 7 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 14 24 -1.</_>
        <_>
          14 1 7 24 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 9 3 -1.</_>
        <_>
          10 10 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 11 2 -1.</_>
        <_>
          4 11 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 21 9 -1.</_>
        <_>
          8 7 7 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 18 6 -1.</_>
        <_>
          9 19 9 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 8 24 -1.</_>
        <_>
          0 1 4 12 2.</_>
        <_>
          4 13 4 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 9 3 -1.</_>
        <_>
          6 12 9 1 3.</_></rects>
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
          17 13 6 12 -1.</_>
        <_>
          17 19 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 5 10 -1.</_>
        <_>
          6 20 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 20 22 4 -1.</_>
        <_>
          14 20 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 12 12 -1.</_>
        <_>
          1 0 6 6 2.</_>
        <_>
          7 6 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 15 18 -1.</_>
        <_>
          8 7 5 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 5 6 13 -1.</_>
        <_>
          16 5 2 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 8 8 -1.</_>
        <_>
          0 3 4 4 2.</_>
        <_>
          4 7 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 7 9 -1.</_>
        <_>
          9 18 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 8 10 -1.</_>
        <_>
          8 10 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 14 3 3 -1.</_>
        <_>
          11 15 3 1 3.</_></rects>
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
          21 2 3 22 -1.</_>
        <_>
          22 2 1 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 16 12 -1.</_>
        <_>
          7 14 16 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 6 2 8 -1.</_>
        <_>
          19 10 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 9 15 -1.</_>
        <_>
          19 9 3 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 18 3 -1.</_>
        <_>
          7 4 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 24 24 -1.</_>
        <_>
          8 8 8 8 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 6 13 -1.</_>
        <_>
          15 10 3 13 2.</_></rects>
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
          3 19 21 6 -1.</_>
        <_>
          10 21 7 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 18 8 -1.</_>
        <_>
          6 3 6 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 16 2 -1.</_>
        <_>
          1 11 8 1 2.</_>
        <_>
          9 12 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 19 7 6 -1.</_>
        <_>
          18 22 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 12 12 -1.</_>
        <_>
          13 11 4 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 7 12 -1.</_>
        <_>
          8 16 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 2 3 16 -1.</_>
        <_>
          21 2 1 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 18 20 -1.</_>
        <_>
          0 2 9 10 2.</_>
        <_>
          9 12 9 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 12 1 -1.</_>
        <_>
          9 3 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 20 20 -1.</_>
        <_>
          5 1 10 10 2.</_>
        <_>
          15 11 10 10 2.</_></rects>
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
          19 2 6 10 -1.</_>
        <_>
          19 2 3 5 2.</_>
        <_>
          22 7 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 12 15 -1.</_>
        <_>
          15 0 4 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 8 3 -1.</_>
        <_>
          2 12 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 3 19 -1.</_>
        <_>
          4 5 1 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 20 18 -1.</_>
        <_>
          3 11 20 9 2.</_></rects>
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
          15 12 4 6 -1.</_>
        <_>
          17 12 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 8 2 16 -1.</_>
        <_>
          17 16 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 13 12 -1.</_>
        <_>
          7 19 13 6 2.</_></rects>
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
          13 7 12 18 -1.</_>
        <_>
          13 7 6 9 2.</_>
        <_>
          19 16 6 9 2.</_></rects>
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
          7 22 16 3 -1.</_>
        <_>
          15 22 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 7 3 -1.</_>
        <_>
          8 14 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 6 3 -1.</_>
        <_>
          9 13 6 1 3.</_></rects>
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
          1 0 12 2 -1.</_>
        <_>
          7 0 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 3 4 -1.</_>
        <_>
          11 10 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 12 10 -1.</_>
        <_>
          15 10 6 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 13 2 -1.</_>
        <_>
          10 7 13 1 2.</_></rects>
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
          10 0 8 6 -1.</_>
        <_>
          10 3 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 20 18 4 -1.</_>
        <_>
          12 20 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 9 15 -1.</_>
        <_>
          15 15 9 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 17 11 6 -1.</_>
        <_>
          11 20 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 1 16 -1.</_>
        <_>
          7 17 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 9 20 -1.</_>
        <_>
          5 1 3 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 6 4 -1.</_>
        <_>
          2 9 2 4 3.</_></rects>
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
          4 11 10 10 -1.</_>
        <_>
          9 11 5 10 2.</_></rects>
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
          1 3 8 4 -1.</_>
        <_>
          1 3 4 2 2.</_>
        <_>
          5 5 4 2 2.</_></rects>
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
          0 18 19 4 -1.</_>
        <_>
          0 20 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 15 9 8 -1.</_>
        <_>
          10 19 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 15 22 -1.</_>
        <_>
          12 2 5 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 15 4 -1.</_>
        <_>
          4 6 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 16 10 -1.</_>
        <_>
          9 2 8 5 2.</_>
        <_>
          17 7 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 12 18 -1.</_>
        <_>
          14 4 4 18 3.</_></rects>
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
          7 2 16 8 -1.</_>
        <_>
          7 2 8 4 2.</_>
        <_>
          15 6 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 9 17 -1.</_>
        <_>
          11 8 3 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 14 11 2 -1.</_>
        <_>
          14 15 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 21 4 2 -1.</_>
        <_>
          20 22 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 9 5 9 -1.</_>
        <_>
          14 12 5 3 3.</_></rects>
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
          9 5 14 2 -1.</_>
        <_>
          9 6 14 1 2.</_></rects>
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
          19 8 3 6 -1.</_>
        <_>
          19 11 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 10 12 -1.</_>
        <_>
          0 16 10 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 15 9 -1.</_>
        <_>
          6 10 5 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 17 8 6 -1.</_>
        <_>
          21 17 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 15 10 -1.</_>
        <_>
          14 15 5 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 8 5 -1.</_>
        <_>
          4 14 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 6 20 -1.</_>
        <_>
          3 4 2 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 11 3 -1.</_>
        <_>
          4 3 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 20 10 -1.</_>
        <_>
          1 20 20 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 6 18 -1.</_>
        <_>
          5 2 2 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 20 13 4 -1.</_>
        <_>
          4 22 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 14 3 -1.</_>
        <_>
          8 3 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 21 5 -1.</_>
        <_>
          11 0 7 5 3.</_></rects>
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
          8 5 6 6 -1.</_>
        <_>
          10 5 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 8 6 -1.</_>
        <_>
          11 6 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 12 3 -1.</_>
        <_>
          5 7 4 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 22 18 -1.</_>
        <_>
          3 3 11 9 2.</_>
        <_>
          14 12 11 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 10 12 -1.</_>
        <_>
          11 16 10 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 11 12 -1.</_>
        <_>
          7 12 11 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 10 4 -1.</_>
        <_>
          17 0 5 4 2.</_></rects>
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
          9 2 8 21 -1.</_>
        <_>
          13 2 4 21 2.</_></rects>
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
          10 13 5 12 -1.</_>
        <_>
          10 19 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 14 9 -1.</_>
        <_>
          16 12 7 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 5 1 8 -1.</_>
        <_>
          18 9 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 9 12 -1.</_>
        <_>
          8 11 9 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 16 6 -1.</_>
        <_>
          8 16 16 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 15 23 -1.</_>
        <_>
          12 0 5 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 11 2 -1.</_>
        <_>
          12 12 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 3 3 -1.</_>
        <_>
          12 11 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 21 12 4 -1.</_>
        <_>
          6 21 6 4 2.</_></rects>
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
          15 8 10 12 -1.</_>
        <_>
          15 8 5 6 2.</_>
        <_>
          20 14 5 6 2.</_></rects>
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
          5 3 9 14 -1.</_>
        <_>
          8 3 3 14 3.</_></rects>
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
          2 6 23 18 -1.</_>
        <_>
          2 12 23 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 12 9 -1.</_>
        <_>
          9 9 4 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 22 22 -1.</_>
        <_>
          1 12 22 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 8 3 -1.</_>
        <_>
          12 10 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 6 5 -1.</_>
        <_>
          5 3 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 2 6 11 -1.</_>
        <_>
          21 2 3 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 15 13 -1.</_>
        <_>
          5 5 5 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 18 15 -1.</_>
        <_>
          7 15 6 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 17 3 8 -1.</_>
        <_>
          7 21 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 21 24 -1.</_>
        <_>
          2 12 21 12 2.</_></rects>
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
          2 0 20 8 -1.</_>
        <_>
          2 4 20 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 21 21 -1.</_>
        <_>
          8 8 7 7 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 24 12 1 -1.</_>
        <_>
          16 24 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 7 4 -1.</_>
        <_>
          9 5 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 23 12 2 -1.</_>
        <_>
          17 23 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 4 4 -1.</_>
        <_>
          2 12 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 18 9 -1.</_>
        <_>
          6 9 6 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 14 4 -1.</_>
        <_>
          4 0 7 2 2.</_>
        <_>
          11 2 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 6 22 -1.</_>
        <_>
          7 3 2 22 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 3 6 -1.</_>
        <_>
          14 6 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 15 4 10 -1.</_>
        <_>
          18 20 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 18 8 2 -1.</_>
        <_>
          5 18 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 8 3 16 -1.</_>
        <_>
          19 8 1 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 11 4 -1.</_>
        <_>
          5 17 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 18 9 -1.</_>
        <_>
          7 15 6 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 15 4 2 -1.</_>
        <_>
          16 16 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 10 14 -1.</_>
        <_>
          7 11 5 7 2.</_>
        <_>
          12 18 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 21 20 2 -1.</_>
        <_>
          5 21 10 1 2.</_>
        <_>
          15 22 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 4 6 10 -1.</_>
        <_>
          19 4 3 5 2.</_>
        <_>
          22 9 3 5 2.</_></rects>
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
          19 13 6 1 -1.</_>
        <_>
          22 13 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 18 12 6 -1.</_>
        <_>
          19 18 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 10 1 14 -1.</_>
        <_>
          24 17 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 8 15 -1.</_>
        <_>
          9 14 8 5 3.</_></rects>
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
          7 7 7 18 -1.</_>
        <_>
          7 16 7 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 10 10 -1.</_>
        <_>
          5 17 10 5 2.</_></rects>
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
          3 15 22 10 -1.</_>
        <_>
          3 20 22 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 10 9 -1.</_>
        <_>
          12 13 5 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 4 15 -1.</_>
        <_>
          2 14 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 11 4 -1.</_>
        <_>
          13 12 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 8 6 -1.</_>
        <_>
          1 6 4 3 2.</_>
        <_>
          5 9 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 7 9 -1.</_>
        <_>
          6 12 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 18 12 -1.</_>
        <_>
          9 13 6 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 1 18 -1.</_>
        <_>
          1 6 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 6 4 -1.</_>
        <_>
          12 8 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 15 12 -1.</_>
        <_>
          8 13 5 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 4 24 -1.</_>
        <_>
          5 9 4 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 16 4 -1.</_>
        <_>
          0 18 16 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 22 14 3 -1.</_>
        <_>
          9 22 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 13 9 -1.</_>
        <_>
          5 15 13 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 18 24 -1.</_>
        <_>
          6 12 18 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 5 2 14 -1.</_>
        <_>
          22 5 1 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 6 2 -1.</_>
        <_>
          13 11 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 9 6 3 -1.</_>
        <_>
          16 10 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 17 12 8 -1.</_>
        <_>
          5 17 4 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 7 15 -1.</_>
        <_>
          15 15 7 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 18 5 6 -1.</_>
        <_>
          13 21 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 14 10 -1.</_>
        <_>
          0 2 7 5 2.</_>
        <_>
          7 7 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 21 9 -1.</_>
        <_>
          7 0 7 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 10 14 -1.</_>
        <_>
          10 7 5 7 2.</_>
        <_>
          15 14 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 14 2 -1.</_>
        <_>
          6 8 7 1 2.</_>
        <_>
          13 9 7 1 2.</_></rects>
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
          2 2 8 8 -1.</_>
        <_>
          2 2 4 4 2.</_>
        <_>
          6 6 4 4 2.</_></rects>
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
          7 7 6 3 -1.</_>
        <_>
          7 8 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 24 16 -1.</_>
        <_>
          0 14 24 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 10 2 -1.</_>
        <_>
          7 1 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 11 3 -1.</_>
        <_>
          11 9 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 22 2 -1.</_>
        <_>
          0 2 11 1 2.</_>
        <_>
          11 3 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 7 6 -1.</_>
        <_>
          11 12 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 8 2 -1.</_>
        <_>
          4 14 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 6 12 -1.</_>
        <_>
          10 9 3 6 2.</_>
        <_>
          13 15 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          24 7 1 18 -1.</_>
        <_>
          24 13 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 12 2 -1.</_>
        <_>
          17 3 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 23 24 -1.</_>
        <_>
          1 9 23 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 18 9 -1.</_>
        <_>
          12 9 6 3 9.</_></rects>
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
          1 12 10 2 -1.</_>
        <_>
          6 12 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 14 4 -1.</_>
        <_>
          11 6 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 13 4 -1.</_>
        <_>
          2 16 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 12 2 -1.</_>
        <_>
          0 3 6 1 2.</_>
        <_>
          6 4 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 19 6 6 -1.</_>
        <_>
          3 19 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 24 1 -1.</_>
        <_>
          9 2 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 6 20 -1.</_>
        <_>
          5 0 2 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 9 16 -1.</_>
        <_>
          13 2 3 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 24 15 -1.</_>
        <_>
          9 5 8 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 9 21 -1.</_>
        <_>
          5 0 3 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 4 6 -1.</_>
        <_>
          2 16 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 2 3 23 -1.</_>
        <_>
          19 2 1 23 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 22 20 -1.</_>
        <_>
          0 0 11 10 2.</_>
        <_>
          11 10 11 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 16 16 -1.</_>
        <_>
          4 0 8 8 2.</_>
        <_>
          12 8 8 8 2.</_></rects>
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
          10 21 14 4 -1.</_>
        <_>
          10 23 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 17 24 -1.</_>
        <_>
          3 8 17 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 7 15 -1.</_>
        <_>
          10 15 7 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 18 17 4 -1.</_>
        <_>
          6 20 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 1 10 -1.</_>
        <_>
          14 16 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 15 9 -1.</_>
        <_>
          11 8 5 9 3.</_></rects>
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
          7 8 12 16 -1.</_>
        <_>
          11 8 4 16 3.</_></rects>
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
          2 24 22 1 -1.</_>
        <_>
          13 24 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 6 3 -1.</_>
        <_>
          10 11 2 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 10 5 2 -1.</_>
        <_>
          14 11 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 8 12 -1.</_>
        <_>
          4 16 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 16 18 -1.</_>
        <_>
          0 8 16 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 11 6 -1.</_>
        <_>
          0 19 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 12 12 -1.</_>
        <_>
          12 13 6 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 8 8 -1.</_>
        <_>
          3 18 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 4 10 6 -1.</_>
        <_>
          15 4 5 3 2.</_>
        <_>
          20 7 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 1 6 4 -1.</_>
        <_>
          21 1 3 4 2.</_></rects>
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
          4 8 8 15 -1.</_>
        <_>
          8 8 4 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 21 6 -1.</_>
        <_>
          4 6 21 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 7 3 -1.</_>
        <_>
          12 9 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 9 6 -1.</_>
        <_>
          12 4 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 6 13 -1.</_>
        <_>
          13 2 2 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 18 18 -1.</_>
        <_>
          6 7 6 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 8 16 -1.</_>
        <_>
          0 7 4 8 2.</_>
        <_>
          4 15 4 8 2.</_></rects>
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
          6 16 13 4 -1.</_>
        <_>
          6 18 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 15 6 -1.</_>
        <_>
          2 16 15 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 15 -1.</_>
        <_>
          2 0 2 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 9 2 -1.</_>
        <_>
          10 7 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 3 6 20 -1.</_>
        <_>
          18 3 2 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 8 4 -1.</_>
        <_>
          12 6 8 2 2.</_></rects>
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
          6 3 8 9 -1.</_>
        <_>
          10 3 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 12 16 -1.</_>
        <_>
          3 3 6 8 2.</_>
        <_>
          9 11 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 6 9 -1.</_>
        <_>
          7 1 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 6 8 -1.</_>
        <_>
          11 13 6 4 2.</_></rects>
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
          6 17 8 8 -1.</_>
        <_>
          6 21 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 18 10 -1.</_>
        <_>
          5 8 9 5 2.</_>
        <_>
          14 13 9 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 6 6 -1.</_>
        <_>
          0 5 3 3 2.</_>
        <_>
          3 8 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 14 5 3 -1.</_>
        <_>
          15 15 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 3 3 -1.</_>
        <_>
          17 10 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 6 18 -1.</_>
        <_>
          0 15 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 13 9 3 -1.</_>
        <_>
          12 14 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 23 7 2 -1.</_>
        <_>
          1 24 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 7 12 -1.</_>
        <_>
          9 17 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 12 5 -1.</_>
        <_>
          13 14 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 2 5 -1.</_>
        <_>
          11 6 1 5 2.</_></rects>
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
          0 0 25 20 -1.</_>
        <_>
          0 10 25 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 2 -1.</_>
        <_>
          0 1 20 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 6 2 -1.</_>
        <_>
          4 0 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 13 18 -1.</_>
        <_>
          12 11 13 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 21 4 -1.</_>
        <_>
          1 9 21 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 5 18 -1.</_>
        <_>
          4 16 5 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 16 8 -1.</_>
        <_>
          5 15 16 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 4 16 -1.</_>
        <_>
          2 7 2 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 20 24 -1.</_>
        <_>
          3 8 20 8 3.</_></rects>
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
          1 7 18 18 -1.</_>
        <_>
          7 13 6 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 15 3 -1.</_>
        <_>
          6 15 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 12 16 13 -1.</_>
        <_>
          10 12 8 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 11 8 2 -1.</_>
        <_>
          16 12 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 14 10 -1.</_>
        <_>
          13 9 7 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 22 6 2 -1.</_>
        <_>
          3 22 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 9 6 -1.</_>
        <_>
          9 18 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 10 16 -1.</_>
        <_>
          15 0 5 8 2.</_>
        <_>
          20 8 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 9 14 -1.</_>
        <_>
          17 2 3 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 0 6 23 -1.</_>
        <_>
          22 0 3 23 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 12 2 3 -1.</_>
        <_>
          16 13 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 2 14 -1.</_>
        <_>
          0 15 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 18 4 -1.</_>
        <_>
          0 18 18 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 11 9 -1.</_>
        <_>
          6 16 11 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 22 10 3 -1.</_>
        <_>
          18 22 5 3 2.</_></rects>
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
          0 8 24 6 -1.</_>
        <_>
          8 10 8 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 7 8 -1.</_>
        <_>
          14 8 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 16 1 -1.</_>
        <_>
          10 2 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 15 9 3 -1.</_>
        <_>
          10 16 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 12 6 -1.</_>
        <_>
          1 2 6 3 2.</_>
        <_>
          7 5 6 3 2.</_></rects>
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
          8 4 12 21 -1.</_>
        <_>
          12 4 4 21 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 18 12 -1.</_>
        <_>
          8 13 6 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 17 15 4 -1.</_>
        <_>
          4 19 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 12 2 -1.</_>
        <_>
          2 10 6 1 2.</_>
        <_>
          8 11 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 20 10 1 -1.</_>
        <_>
          18 20 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 10 14 -1.</_>
        <_>
          0 3 5 7 2.</_>
        <_>
          5 10 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 15 12 10 -1.</_>
        <_>
          8 15 4 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 20 18 4 -1.</_>
        <_>
          5 22 18 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 10 2 -1.</_>
        <_>
          2 10 5 1 2.</_>
        <_>
          7 11 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 3 12 -1.</_>
        <_>
          3 5 1 12 3.</_></rects>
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
          7 11 14 14 -1.</_>
        <_>
          7 18 14 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 9 2 14 -1.</_>
        <_>
          15 16 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 12 4 -1.</_>
        <_>
          5 17 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 25 18 -1.</_>
        <_>
          0 10 25 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 8 1 2 -1.</_>
        <_>
          15 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 12 4 -1.</_>
        <_>
          8 2 6 2 2.</_>
        <_>
          14 4 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 8 10 -1.</_>
        <_>
          0 0 4 5 2.</_>
        <_>
          4 5 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 15 10 -1.</_>
        <_>
          8 14 5 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 24 15 -1.</_>
        <_>
          9 15 8 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 21 12 -1.</_>
        <_>
          10 14 7 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 18 12 3 -1.</_>
        <_>
          7 18 6 3 2.</_></rects>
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
          3 2 21 20 -1.</_>
        <_>
          3 12 21 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 4 3 -1.</_>
        <_>
          9 13 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 21 6 4 -1.</_>
        <_>
          18 23 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 16 15 9 -1.</_>
        <_>
          13 19 5 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 15 12 -1.</_>
        <_>
          2 12 15 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 22 15 -1.</_>
        <_>
          3 5 22 5 3.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
