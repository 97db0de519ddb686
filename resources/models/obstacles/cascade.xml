<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>25</height>
  <width>25</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>9.9500000000000000e-01</minHitRate>
    <maxFalseAlarm>5.0000000000000000e-01</maxFalseAlarm>
    <weightTrimRate>9.4999999999999996e-01</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>40</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>ALL</mode></featureParams>
  <stageNum>14</stageNum>
  <stages>
    <_>
      <maxWeakCount>34</maxWeakCount>
      <stageThreshold>-2.0177221298217773e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -2.2036158479750156e-03</internalNodes>
          <leafValues>
            4.1708949208259583e-01 -4.1758516430854797e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 9.6857436001300812e-03</internalNodes>
          <leafValues>
            -2.4810133874416351e-01 5.3524315357208252e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -1.9969861023128033e-03</internalNodes>
          <leafValues>
            4.5602592825889587e-01 -2.3449866473674774e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -1.4998783590272069e-03</internalNodes>
          <leafValues>
            -5.6092685461044312e-01 1.8111777305603027e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 2.5215721689164639e-03</internalNodes>
          <leafValues>
            1.6387978196144104e-01 -6.6473829746246338e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 -5.9663075953722000e-03</internalNodes>
          <leafValues>
            5.8513426780700684e-01 -1.9918085634708405e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -9.2909462749958038e-02</internalNodes>
          <leafValues>
            3.2358461618423462e-01 -2.8523728251457214e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 2.7897653635591269e-03</internalNodes>
          <leafValues>
            -1.8103003501892090e-01 5.0435107946395874e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 1.1427355930209160e-02</internalNodes>
          <leafValues>
            -1.7974486947059631e-01 4.4012579321861267e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -1.0291152866557240e-03</internalNodes>
          <leafValues>
            3.8055986166000366e-01 -2.5569605827331543e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -5.9898348990827799e-04</internalNodes>
          <leafValues>
            3.5930490493774414e-01 -1.8162038922309875e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -3.5921172238886356e-03</internalNodes>
          <leafValues>
            4.9174341559410095e-01 -1.1873662471771240e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 1.1802512407302856e-01</internalNodes>
          <leafValues>
            1.1406914889812469e-01 -5.2126395702362061e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 2.5739491684362292e-04</internalNodes>
          <leafValues>
            -2.8258779644966125e-01 2.0707382261753082e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 -4.6442747116088867e-03</internalNodes>
          <leafValues>
            5.3508967161178589e-01 -1.2502020597457886e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 1.0338209569454193e-02</internalNodes>
          <leafValues>
            -9.5470674335956573e-02 5.4537379741668701e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 -1.5396293997764587e-01</internalNodes>
          <leafValues>
            3.2935804128646851e-01 -2.0409868657588959e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 5.6657707318663597e-04</internalNodes>
          <leafValues>
            -1.7357663810253143e-01 3.9515736699104309e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 9.4150137156248093e-03</internalNodes>
          <leafValues>
            -1.2059608846902847e-01 4.1477242112159729e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -2.4920384748838842e-04</internalNodes>
          <leafValues>
            -3.5692739486694336e-01 1.7216441035270691e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 5.3995316848158836e-03</internalNodes>
          <leafValues>
            -1.5808892250061035e-01 3.5880157351493835e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -5.6373765692114830e-03</internalNodes>
          <leafValues>
            3.0186682939529419e-01 -1.8266323208808899e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 -6.1258440837264061e-05</internalNodes>
          <leafValues>
            2.2274050116539001e-01 -3.3520036935806274e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -6.2058372423052788e-03</internalNodes>
          <leafValues>
            -4.2330080270767212e-01 1.5356618165969849e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 1.2329386547207832e-02</internalNodes>
          <leafValues>
            -1.0453536361455917e-01 5.5646604299545288e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 -1.3090900029055774e-04</internalNodes>
          <leafValues>
            1.9168488681316376e-01 -3.0024799704551697e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 -1.5940172597765923e-03</internalNodes>
          <leafValues>
            3.7447044253349304e-01 -1.3473002612590790e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -1.0789662155730184e-05</internalNodes>
          <leafValues>
            2.0197974145412445e-01 -2.9357343912124634e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 5.3623933345079422e-03</internalNodes>
          <leafValues>
            -9.2250674962997437e-02 5.4666596651077271e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -1.6107707051560283e-04</internalNodes>
          <leafValues>
            2.7523484826087952e-01 -1.6136123239994049e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 5.5534220300614834e-03</internalNodes>
          <leafValues>
            -1.2863686680793762e-01 3.1599053740501404e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -3.8810569094493985e-04</internalNodes>
          <leafValues>
            2.3400685191154480e-01 -1.8218199908733368e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 -7.0084124803543091e-02</internalNodes>
          <leafValues>
            3.7167832255363464e-01 -1.2310547381639481e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 2.3219273134600371e-04</internalNodes>
          <leafValues>
            2.1028922498226166e-01 -2.6900553703308105e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>40</maxWeakCount>
      <stageThreshold>-2.4631772041320801e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 34 -3.7654530024155974e-04</internalNodes>
          <leafValues>
            2.5884500145912170e-01 -3.7849509716033936e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 2.9574800282716751e-02</internalNodes>
          <leafValues>
            -2.0343030989170074e-01 4.8229750990867615e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -2.3293914273381233e-03</internalNodes>
          <leafValues>
            -5.8085507154464722e-01 1.4479519426822662e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 9.0785569045692682e-04</internalNodes>
          <leafValues>
            1.7515623569488525e-01 -4.6555763483047485e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 8.1908516585826874e-03</internalNodes>
          <leafValues>
            -2.1728324890136719e-01 3.5946759581565857e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 4.7510087490081787e-02</internalNodes>
          <leafValues>
            1.0936619341373444e-01 -6.0486793518066406e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -7.3914099484682083e-03</internalNodes>
          <leafValues>
            4.9366155266761780e-01 -1.3140815496444702e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -2.0011179149150848e-03</internalNodes>
          <leafValues>
            3.0556818842887878e-01 -2.1456143260002136e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 -8.1302355974912643e-03</internalNodes>
          <leafValues>
            3.3427730202674866e-01 -1.9160060584545135e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 -1.4208430051803589e-01</internalNodes>
          <leafValues>
            -4.8671671748161316e-01 1.2296070158481598e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 4.1739586740732193e-03</internalNodes>
          <leafValues>
            -2.0371034741401672e-01 2.8281643986701965e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -4.2041964828968048e-02</internalNodes>
          <leafValues>
            3.1955528259277344e-01 -1.9076351821422577e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 1.0685794986784458e-02</internalNodes>
          <leafValues>
            -1.2330525368452072e-01 4.2957758903503418e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -1.3970808126032352e-02</internalNodes>
          <leafValues>
            2.8542289137840271e-01 -2.1448788046836853e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -1.0472873691469431e-04</internalNodes>
          <leafValues>
            2.2187237441539764e-01 -2.2525173425674438e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 3.2783804927021265e-03</internalNodes>
          <leafValues>
            -7.4523620307445526e-02 5.4989302158355713e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 1.0277528781443834e-03</internalNodes>
          <leafValues>
            9.0370871126651764e-02 -4.9790713191032410e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 1.6796060663182288e-04</internalNodes>
          <leafValues>
            -2.6765623688697815e-01 1.6648292541503906e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 6.2922053039073944e-03</internalNodes>
          <leafValues>
            -1.2092249095439911e-01 4.1971781849861145e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 3.3439053222537041e-03</internalNodes>
          <leafValues>
            -1.1279403418302536e-01 4.1355592012405396e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 1.1582464724779129e-01</internalNodes>
          <leafValues>
            5.1063962280750275e-02 -9.8492997884750366e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -6.0438248328864574e-04</internalNodes>
          <leafValues>
            1.7292422056198120e-01 -2.4044752120971680e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -1.2691456358879805e-03</internalNodes>
          <leafValues>
            2.7311819791793823e-01 -1.4853966236114502e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 -2.2712796926498413e-03</internalNodes>
          <leafValues>
            -4.9869209527969360e-01 7.4206173419952393e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 1.0835484135895967e-03</internalNodes>
          <leafValues>
            -9.2463932931423187e-02 4.0797230601310730e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 1.7459809780120850e-02</internalNodes>
          <leafValues>
            1.0183944553136826e-01 -3.6226433515548706e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 -1.8621393246576190e-03</internalNodes>
          <leafValues>
            4.1509905457496643e-01 -9.6698991954326630e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 -1.7365074018016458e-04</internalNodes>
          <leafValues>
            -2.3471230268478394e-01 1.6760598123073578e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 5.2712560864165425e-04</internalNodes>
          <leafValues>
            -2.4912680685520172e-01 1.4669407904148102e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 8.0975219607353210e-03</internalNodes>
          <leafValues>
            -7.3288969695568085e-02 5.0499433279037476e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -3.2722775358706713e-04</internalNodes>
          <leafValues>
            1.6794499754905701e-01 -2.0992425084114075e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 1.2486223131418228e-02</internalNodes>
          <leafValues>
            -1.1274358630180359e-01 3.4450876712799072e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 2.6347458362579346e-02</internalNodes>
          <leafValues>
            4.7777038067579269e-02 -8.5610455274581909e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 -3.9343042299151421e-03</internalNodes>
          <leafValues>
            2.3526622354984283e-01 -1.7135885357856750e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 -7.4579089414328337e-04</internalNodes>
          <leafValues>
            -3.2347834110260010e-01 1.1412867158651352e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -1.0253982618451118e-02</internalNodes>
          <leafValues>
            5.1900726556777954e-01 -7.8619100153446198e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 9.9402200430631638e-03</internalNodes>
          <leafValues>
            -9.7384229302406311e-02 3.4459647536277771e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 5.0592981278896332e-03</internalNodes>
          <leafValues>
            -6.8477392196655273e-02 4.9175897240638733e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -1.7956705996766686e-03</internalNodes>
          <leafValues>
            2.1205519139766693e-01 -1.7624521255493164e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -4.8097930848598480e-02</internalNodes>
          <leafValues>
            2.5979521870613098e-01 -1.3230715692043304e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>40</maxWeakCount>
      <stageThreshold>-2.7379779815673828e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 74 5.3776800632476807e-03</internalNodes>
          <leafValues>
            -4.2765411734580994e-01 3.6473163962364197e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 1.3357758522033691e-02</internalNodes>
          <leafValues>
            -2.1285808086395264e-01 4.2387646436691284e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 -1.1816925834864378e-03</internalNodes>
          <leafValues>
            3.2250279188156128e-01 -2.8172841668128967e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 -6.7731470335274935e-04</internalNodes>
          <leafValues>
            2.3505598306655884e-01 -2.4647764861583710e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -8.0741400597617030e-04</internalNodes>
          <leafValues>
            3.1049391627311707e-01 -1.9099405407905579e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 -4.0671722963452339e-03</internalNodes>
          <leafValues>
            3.8600426912307739e-01 -1.3145484030246735e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 4.2004408314824104e-03</internalNodes>
          <leafValues>
            -1.1211478710174561e-01 5.1059198379516602e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 1.8590693362057209e-03</internalNodes>
          <leafValues>
            1.2046708911657333e-01 -4.3890109658241272e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -4.6287267468869686e-03</internalNodes>
          <leafValues>
            3.8458746671676636e-01 -1.3942177593708038e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 -1.1361106298863888e-02</internalNodes>
          <leafValues>
            3.9900743961334229e-01 -1.1909296363592148e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 -2.9299035668373108e-04</internalNodes>
          <leafValues>
            2.1921354532241821e-01 -2.6241260766983032e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 -2.1322816610336304e-03</internalNodes>
          <leafValues>
            -3.4296616911888123e-01 1.5806733071804047e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -6.1005246639251709e-01</internalNodes>
          <leafValues>
            7.7271938323974609e-01 -6.6198647022247314e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 2.4568496737629175e-03</internalNodes>
          <leafValues>
            -1.1930854618549347e-01 3.6518922448158264e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 4.5807667076587677e-02</internalNodes>
          <leafValues>
            8.8658168911933899e-02 -5.7352674007415771e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 3.2731322571635246e-03</internalNodes>
          <leafValues>
            -1.2275708466768265e-01 4.1996660828590393e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 8.2471802830696106e-02</internalNodes>
          <leafValues>
            6.4577579498291016e-02 -7.3020517826080322e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 1.0284521849825978e-03</internalNodes>
          <leafValues>
            -1.5456636250019073e-01 2.8860697150230408e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 -2.7980893850326538e-02</internalNodes>
          <leafValues>
            2.6332351565361023e-01 -1.4706662297248840e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 -2.1281111985445023e-02</internalNodes>
          <leafValues>
            4.1349807381629944e-01 -1.1376934498548508e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 -1.5916079282760620e-02</internalNodes>
          <leafValues>
            -6.5663135051727295e-01 6.5790109336376190e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 -1.3817016035318375e-02</internalNodes>
          <leafValues>
            4.1452568769454956e-01 -1.1446633189916611e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -7.7301129931584001e-04</internalNodes>
          <leafValues>
            2.1149738132953644e-01 -2.2523622214794159e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 -7.4680843390524387e-03</internalNodes>
          <leafValues>
            2.6498624682426453e-01 -1.7322398722171783e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 1.4878019283059984e-04</internalNodes>
          <leafValues>
            -2.3825182020664215e-01 1.8807733058929443e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 6.0087430477142334e-01</internalNodes>
          <leafValues>
            -5.0126366317272186e-02 7.3609590530395508e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 4.2411626782268286e-04</internalNodes>
          <leafValues>
            -2.3625621199607849e-01 1.6966648399829865e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 -1.5118018491193652e-03</internalNodes>
          <leafValues>
            3.3824017643928528e-01 -1.0192450881004333e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 6.6756950691342354e-03</internalNodes>
          <leafValues>
            -8.5260987281799316e-02 4.1057455539703369e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 4.7953957691788673e-03</internalNodes>
          <leafValues>
            -7.4247196316719055e-02 4.9251294136047363e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -4.9669474363327026e-02</internalNodes>
          <leafValues>
            -6.2020760774612427e-01 7.0426404476165771e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 6.2333347159437835e-05</internalNodes>
          <leafValues>
            1.2224592268466949e-01 -2.8309696912765503e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 -6.4201382920145988e-03</internalNodes>
          <leafValues>
            2.3126401007175446e-01 -1.4935927093029022e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 4.2352136969566345e-01</internalNodes>
          <leafValues>
            -7.1349054574966431e-02 5.5280202627182007e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 -1.9423195626586676e-03</internalNodes>
          <leafValues>
            -3.0939877033233643e-01 1.2755244970321655e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 -4.4961776584386826e-03</internalNodes>
          <leafValues>
            5.1564562320709229e-01 -7.5381152331829071e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 -7.3379995301365852e-03</internalNodes>
          <leafValues>
            1.9408822059631348e-01 -2.0717470347881317e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 -1.0846322402358055e-02</internalNodes>
          <leafValues>
            2.9689067602157593e-01 -1.1935173720121384e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 -2.5049947202205658e-02</internalNodes>
          <leafValues>
            4.7846108675003052e-01 -7.1342021226882935e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 -1.3141764793545008e-04</internalNodes>
          <leafValues>
            1.7865131795406342e-01 -2.0667445659637451e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>40</maxWeakCount>
      <stageThreshold>-3.3923845291137695e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 114 2.1078018471598625e-04</internalNodes>
          <leafValues>
            2.1859160065650940e-01 -5.7785320281982422e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 -1.4720123726874590e-03</internalNodes>
          <leafValues>
            2.8368514776229858e-01 -2.8627842664718628e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 -9.1021895059384406e-05</internalNodes>
          <leafValues>
            -4.0366128087043762e-01 1.6916389763355255e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 1.1052735149860382e-02</internalNodes>
          <leafValues>
            -1.8941849470138550e-01 3.5562285780906677e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 -5.3924141684547067e-04</internalNodes>
          <leafValues>
            2.5710922479629517e-01 -2.5619533658027649e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -1.2717641890048981e-02</internalNodes>
          <leafValues>
            3.4318950772285461e-01 -2.1358479559421539e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 9.8442211747169495e-03</internalNodes>
          <leafValues>
            -1.2397018820047379e-01 4.4412907958030701e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -1.3635061681270599e-02</internalNodes>
          <leafValues>
            2.4652840197086334e-01 -2.1285979449748993e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 -2.5765608996152878e-02</internalNodes>
          <leafValues>
            -6.6690158843994141e-01 8.3288036286830902e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 -1.1147791519761086e-02</internalNodes>
          <leafValues>
            4.2669168114662170e-01 -1.6638235747814178e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 1.9880244135856628e-01</internalNodes>
          <leafValues>
            6.8045184016227722e-02 -8.0779898166656494e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 -1.1917199939489365e-02</internalNodes>
          <leafValues>
            2.9299938678741455e-01 -1.5468026697635651e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 -8.1100268289446831e-03</internalNodes>
          <leafValues>
            -5.5103290081024170e-01 7.6432935893535614e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 -1.4646162744611502e-03</internalNodes>
          <leafValues>
            2.0756667852401733e-01 -2.2379630804061890e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 -7.2375461459159851e-03</internalNodes>
          <leafValues>
            3.3373618125915527e-01 -1.3670833408832550e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 2.2533543407917023e-02</internalNodes>
          <leafValues>
            9.7986698150634766e-02 -4.7132730484008789e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 1.7018888611346483e-03</internalNodes>
          <leafValues>
            -1.1717292666435242e-01 3.8327100872993469e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 5.8458105195313692e-04</internalNodes>
          <leafValues>
            -2.5060480833053589e-01 1.6649203002452850e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 -2.4676134809851646e-02</internalNodes>
          <leafValues>
            3.7858986854553223e-01 -1.1409840732812881e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 -1.7343633808195591e-03</internalNodes>
          <leafValues>
            1.7848835885524750e-01 -2.6895716786384583e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 6.2049191910773516e-04</internalNodes>
          <leafValues>
            2.2043451666831970e-01 -1.7572097480297089e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 1.0353539255447686e-04</internalNodes>
          <leafValues>
            1.3850185275077820e-01 -2.9807877540588379e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 -2.5344386696815491e-02</internalNodes>
          <leafValues>
            4.7016036510467529e-01 -1.2702825665473938e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 -2.0557131618261337e-02</internalNodes>
          <leafValues>
            -4.6999132633209229e-01 8.3417721092700958e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 -1.6970356926321983e-02</internalNodes>
          <leafValues>
            7.1240949630737305e-01 -6.1293695122003555e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 2.7324906550347805e-03</internalNodes>
          <leafValues>
            -1.0873270779848099e-01 3.2215404510498047e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 1.0913659352809191e-03</internalNodes>
          <leafValues>
            8.3043038845062256e-02 -3.9125946164131165e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 -1.3336162082850933e-03</internalNodes>
          <leafValues>
            3.4460240602493286e-01 -1.0443738102912903e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 6.6853908356279135e-04</internalNodes>
          <leafValues>
            -1.4143955707550049e-01 2.9113256931304932e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 -3.8372843991965055e-03</internalNodes>
          <leafValues>
            -3.8245165348052979e-01 9.2404186725616455e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 -5.5645508691668510e-03</internalNodes>
          <leafValues>
            2.7468529343605042e-01 -1.2517087161540985e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 2.2389613091945648e-02</internalNodes>
          <leafValues>
            -1.2374940514564514e-01 3.0943644046783447e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 -5.8481939136981964e-02</internalNodes>
          <leafValues>
            -6.9510561227798462e-01 4.6161819249391556e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 1.0759786528069526e-04</internalNodes>
          <leafValues>
            1.5628907084465027e-01 -1.9171848893165588e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 1.0451770322106313e-05</internalNodes>
          <leafValues>
            -1.6208299994468689e-01 1.8032772839069366e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 -1.4964779838919640e-02</internalNodes>
          <leafValues>
            1.8760134279727936e-01 -1.5888182818889618e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 6.7614158615469933e-03</internalNodes>
          <leafValues>
            -1.1715599149465561e-01 3.1064140796661377e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 -1.5089776752574835e-05</internalNodes>
          <leafValues>
            -2.5693157315254211e-01 1.3826745748519897e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 -8.9504411444067955e-03</internalNodes>
          <leafValues>
            3.8834795355796814e-01 -8.9777387678623199e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 3.2444135285913944e-03</internalNodes>
          <leafValues>
            1.1588036268949509e-01 -3.5560461878776550e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>40</maxWeakCount>
      <stageThreshold>-1.6608237028121948e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 153 -1.7037210054695606e-03</internalNodes>
          <leafValues>
            3.2999834418296814e-01 -3.5101038217544556e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 1.0514940368011594e-04</internalNodes>
          <leafValues>
            -4.2011198401451111e-01 1.8804974853992462e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 2.1392158232629299e-03</internalNodes>
          <leafValues>
            -1.6919457912445068e-01 4.0897116065025330e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 -3.0628899112343788e-03</internalNodes>
          <leafValues>
            2.9778492450714111e-01 -2.0682889223098755e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 -8.5084345191717148e-03</internalNodes>
          <leafValues>
            3.2837530970573425e-01 -2.0695564150810242e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 -4.7644134610891342e-03</internalNodes>
          <leafValues>
            2.6588356494903564e-01 -2.3012225329875946e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 -1.0760386940091848e-03</internalNodes>
          <leafValues>
            3.2016038894653320e-01 -1.6184374690055847e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 7.8214136883616447e-03</internalNodes>
          <leafValues>
            -1.5571776032447815e-01 3.1082010269165039e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 -1.8645708262920380e-01</internalNodes>
          <leafValues>
            -6.7640894651412964e-01 7.3912046849727631e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 4.8204444348812103e-02</internalNodes>
          <leafValues>
            9.4821929931640625e-02 -5.3671705722808838e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 3.4654425689950585e-04</internalNodes>
          <leafValues>
            -2.8629454970359802e-01 1.5962368249893188e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 -4.4656665995717049e-03</internalNodes>
          <leafValues>
            5.7074564695358276e-01 -8.5885405540466309e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -1.0804273188114166e-02</internalNodes>
          <leafValues>
            4.9178260564804077e-01 -8.4573887288570404e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 2.1431315690279007e-04</internalNodes>
          <leafValues>
            1.3251519203186035e-01 -3.8148701190948486e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 -1.0477781295776367e-02</internalNodes>
          <leafValues>
            3.4462037682533264e-01 -1.2443822622299194e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 -1.1852351017296314e-03</internalNodes>
          <leafValues>
            1.7994412779808044e-01 -2.0961079001426697e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 -2.2320257499814034e-02</internalNodes>
          <leafValues>
            3.8065043091773987e-01 -1.0454080253839493e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 2.9431313741952181e-03</internalNodes>
          <leafValues>
            -1.7752094566822052e-01 2.5225329399108887e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 -1.9599869847297668e-03</internalNodes>
          <leafValues>
            -2.9191884398460388e-01 1.3729088008403778e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 6.8316925317049026e-03</internalNodes>
          <leafValues>
            1.3394775986671448e-01 -3.1266048550605774e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 -1.0807261802256107e-02</internalNodes>
          <leafValues>
            2.3205675184726715e-01 -1.6884486377239227e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 4.4331941753625870e-03</internalNodes>
          <leafValues>
            -6.6847011446952820e-02 6.2600159645080566e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 -6.9321352057158947e-03</internalNodes>
          <leafValues>
            2.4219107627868652e-01 -1.4659968018531799e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 6.0919206589460373e-04</internalNodes>
          <leafValues>
            -1.2829084694385529e-01 2.9241961240768433e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 -2.5087008252739906e-03</internalNodes>
          <leafValues>
            5.1223129034042358e-01 -7.1244582533836365e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 -3.6377544165588915e-04</internalNodes>
          <leafValues>
            -2.6295891404151917e-01 1.2565694749355316e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 9.2020593583583832e-03</internalNodes>
          <leafValues>
            -1.3890643417835236e-01 2.5835213065147400e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 -1.2424368469510227e-04</internalNodes>
          <leafValues>
            1.7704416811466217e-01 -2.4301774799823761e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 3.2760901376605034e-03</internalNodes>
          <leafValues>
            2.6223695278167725e-01 -2.1970394253730774e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 -3.4563418012112379e-05</internalNodes>
          <leafValues>
            1.9744457304477692e-01 -2.2710658609867096e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 4.6926014125347137e-02</internalNodes>
          <leafValues>
            5.6303508579730988e-02 -6.1561650037765503e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 -1.0421148035675287e-03</internalNodes>
          <leafValues>
            3.3379706740379333e-01 -1.1191201955080032e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 7.8596388921141624e-03</internalNodes>
          <leafValues>
            -1.2237411737442017e-01 2.5839444994926453e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 -7.6931819785386324e-04</internalNodes>
          <leafValues>
            -3.0766037106513977e-01 1.0924097895622253e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 -5.0474870949983597e-03</internalNodes>
          <leafValues>
            5.3261446952819824e-01 -6.6227339208126068e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 8.0536102177575231e-04</internalNodes>
          <leafValues>
            1.9002966582775116e-01 -1.8455156683921814e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 3.1314830994233489e-04</internalNodes>
          <leafValues>
            -1.5332195162773132e-01 2.2498892247676849e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 2.1290576085448265e-02</internalNodes>
          <leafValues>
            -8.2967221736907959e-02 4.1029971837997437e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 1.6213977942243218e-03</internalNodes>
          <leafValues>
            1.0538324713706970e-01 -3.1563365459442139e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 -5.5577256716787815e-04</internalNodes>
          <leafValues>
            2.7708333730697632e-01 -1.2074357271194458e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>40</maxWeakCount>
      <stageThreshold>-2.4308416843414307e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 193 -1.8077958375215530e-03</internalNodes>
          <leafValues>
            3.1226542592048645e-01 -3.0829405784606934e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 1.4002427458763123e-02</internalNodes>
          <leafValues>
            -2.0580901205539703e-01 3.9115747809410095e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 -1.1123497970402241e-03</internalNodes>
          <leafValues>
            2.7805542945861816e-01 -2.4077394604682922e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 -2.7726930566132069e-03</internalNodes>
          <leafValues>
            -5.1719915866851807e-01 1.2811808288097382e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 -2.7746646082960069e-05</internalNodes>
          <leafValues>
            1.7699491977691650e-01 -3.4592592716217041e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 -8.1775691360235214e-03</internalNodes>
          <leafValues>
            3.3958134055137634e-01 -1.5018011629581451e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 -2.9737241566181183e-03</internalNodes>
          <leafValues>
            4.3299442529678345e-01 -1.1094446480274200e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 3.3430743962526321e-02</internalNodes>
          <leafValues>
            5.8876022696495056e-02 -7.8045284748077393e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 1.4571726787835360e-03</internalNodes>
          <leafValues>
            -1.6220173239707947e-01 2.7147090435028076e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 -2.3773308843374252e-02</internalNodes>
          <leafValues>
            -6.1546200513839722e-01 6.1890296638011932e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 6.2796659767627716e-04</internalNodes>
          <leafValues>
            -1.9340738654136658e-01 1.9828042387962341e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 -9.6177104860544205e-03</internalNodes>
          <leafValues>
            5.0392740964889526e-01 -8.3091743290424347e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 2.9483097791671753e-01</internalNodes>
          <leafValues>
            -6.3719965517520905e-02 6.3561272621154785e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 -3.2114256173372269e-03</internalNodes>
          <leafValues>
            3.2833063602447510e-01 -1.2825535237789154e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 -2.1567579824477434e-03</internalNodes>
          <leafValues>
            -4.1279578208923340e-01 9.7968578338623047e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 -1.3768505305051804e-03</internalNodes>
          <leafValues>
            2.5569441914558411e-01 -1.7419852316379547e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 1.1330019682645798e-02</internalNodes>
          <leafValues>
            -1.0378850251436234e-01 4.2736652493476868e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 1.3282542349770665e-03</internalNodes>
          <leafValues>
            7.5582586228847504e-02 -5.2879989147186279e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 -1.5761003596708179e-03</internalNodes>
          <leafValues>
            2.2584569454193115e-01 -1.5897923707962036e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 1.1927362065762281e-03</internalNodes>
          <leafValues>
            -1.5825159847736359e-01 2.5153490900993347e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 -1.6841746866703033e-02</internalNodes>
          <leafValues>
            2.7174961566925049e-01 -1.4587913453578949e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 9.0094897896051407e-03</internalNodes>
          <leafValues>
            -1.0202970355749130e-01 3.9279690384864807e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 -4.1095451451838017e-03</internalNodes>
          <leafValues>
            2.1817284822463989e-01 -1.4569768309593201e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 -1.3399314135313034e-02</internalNodes>
          <leafValues>
            -5.8982729911804199e-01 7.0431739091873169e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 1.6122721135616302e-01</internalNodes>
          <leafValues>
            -9.9417440593242645e-02 3.4748673439025879e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 4.0753483772277832e-02</internalNodes>
          <leafValues>
            -9.6127055585384369e-02 4.2656460404396057e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 2.2079097107052803e-03</internalNodes>
          <leafValues>
            -1.8736399710178375e-01 2.0732815563678741e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 -4.2775813490152359e-03</internalNodes>
          <leafValues>
            1.3356104493141174e-01 -2.2908599674701691e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 5.7952350471168756e-04</internalNodes>
          <leafValues>
            1.6829714179039001e-01 -1.8159019947052002e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 1.0911053046584129e-02</internalNodes>
          <leafValues>
            7.2828568518161774e-02 -4.1386517882347107e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 1.8837312236428261e-03</internalNodes>
          <leafValues>
            -7.3525011539459229e-02 4.6908834576606750e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 -6.9762043654918671e-02</internalNodes>
          <leafValues>
            -4.4599092006683350e-01 7.8213319182395935e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 3.2352388370782137e-03</internalNodes>
          <leafValues>
            -1.4684583246707916e-01 2.6348382234573364e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 226 1.9764904864132404e-03</internalNodes>
          <leafValues>
            -1.3067066669464111e-01 2.3696552217006683e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 227 4.5581688173115253e-03</internalNodes>
          <leafValues>
            1.1567578464746475e-01 -3.2166722416877747e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 -4.5552519150078297e-03</internalNodes>
          <leafValues>
            -4.2166250944137573e-01 7.0749923586845398e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 -1.7885253764688969e-03</internalNodes>
          <leafValues>
            2.2214044630527496e-01 -1.7187944054603577e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 1.0711326263844967e-02</internalNodes>
          <leafValues>
            -8.0464281141757965e-02 4.4222822785377502e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 231 4.2879052460193634e-02</internalNodes>
          <leafValues>
            4.2781285941600800e-02 -8.0436259508132935e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 -2.2831461392343044e-03</internalNodes>
          <leafValues>
            3.2088938355445862e-01 -1.0208565741777420e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>40</maxWeakCount>
      <stageThreshold>-3.0410382747650146e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 233 -5.7702802587300539e-04</internalNodes>
          <leafValues>
            2.3431682586669922e-01 -4.6919196844100952e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 3.1603216193616390e-03</internalNodes>
          <leafValues>
            -2.0219515264034271e-01 3.0620509386062622e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 -5.3284754976630211e-03</internalNodes>
          <leafValues>
            4.0021532773971558e-01 -2.2090870141983032e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 2.0518657402135432e-04</internalNodes>
          <leafValues>
            1.4191792905330658e-01 -3.4955242276191711e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 -6.8115331232547760e-03</internalNodes>
          <leafValues>
            5.9079432487487793e-01 -1.1077720671892166e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 238 -2.1759185940027237e-02</internalNodes>
          <leafValues>
            2.7672031521797180e-01 -1.9539409875869751e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 2.8268918395042419e-03</internalNodes>
          <leafValues>
            -1.3249973952770233e-01 3.3654913306236267e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 -5.1909185945987701e-02</internalNodes>
          <leafValues>
            -5.4766684770584106e-01 9.7798705101013184e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 4.1818777099251747e-03</internalNodes>
          <leafValues>
            -1.3399362564086914e-01 3.7304818630218506e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 3.7861286546103656e-04</internalNodes>
          <leafValues>
            -1.7342679202556610e-01 2.3847618699073792e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 6.8153381347656250e-02</internalNodes>
          <leafValues>
            7.2643049061298370e-02 -6.2930721044540405e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 243 3.0229766853153706e-03</internalNodes>
          <leafValues>
            -1.5409477055072784e-01 3.0839613080024719e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 3.9103990420699120e-03</internalNodes>
          <leafValues>
            -1.4288653433322906e-01 4.3222308158874512e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 1.2186746299266815e-01</internalNodes>
          <leafValues>
            4.8546925187110901e-02 -8.4768468141555786e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 5.4258376359939575e-02</internalNodes>
          <leafValues>
            5.2507840096950531e-02 -5.5717235803604126e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 247 -1.3257908634841442e-02</internalNodes>
          <leafValues>
            3.1791633367538452e-01 -1.2289169430732727e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 248 -3.0480357818305492e-03</internalNodes>
          <leafValues>
            2.4855574965476990e-01 -1.7965468764305115e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 -1.2692783493548632e-03</internalNodes>
          <leafValues>
            -4.4288060069084167e-01 8.6370937526226044e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 250 1.6178500372916460e-03</internalNodes>
          <leafValues>
            -1.0699927061796188e-01 3.6471357941627502e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 251 2.8741871938109398e-04</internalNodes>
          <leafValues>
            1.1980419605970383e-01 -2.6069486141204834e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 -7.2661018930375576e-04</internalNodes>
          <leafValues>
            2.1357540786266327e-01 -1.4420714974403381e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 -9.1727636754512787e-03</internalNodes>
          <leafValues>
            3.1597390770912170e-01 -9.7253128886222839e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 -2.3237210698425770e-03</internalNodes>
          <leafValues>
            2.0670001208782196e-01 -1.8215762078762054e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 -9.2352423816919327e-03</internalNodes>
          <leafValues>
            3.4096217155456543e-01 -1.2521551549434662e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 256 2.2853347472846508e-03</internalNodes>
          <leafValues>
            -1.1326821148395538e-01 2.9466715455055237e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 257 -1.4559498056769371e-02</internalNodes>
          <leafValues>
            1.4753426611423492e-01 -2.2978734970092773e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 -1.6818983480334282e-02</internalNodes>
          <leafValues>
            2.8714755177497864e-01 -1.2385146319866180e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 9.1906636953353882e-04</internalNodes>
          <leafValues>
            8.3769693970680237e-02 -4.3378463387489319e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 260 1.3268519192934036e-02</internalNodes>
          <leafValues>
            -1.0997679829597473e-01 3.1378340721130371e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 -9.3432608991861343e-03</internalNodes>
          <leafValues>
            2.2009828686714172e-01 -1.8541897833347321e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 -2.6431300211697817e-03</internalNodes>
          <leafValues>
            2.6158031821250916e-01 -1.3388632237911224e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 5.9352368116378784e-03</internalNodes>
          <leafValues>
            -5.7942390441894531e-02 6.1199390888214111e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 -2.3564619186799973e-04</internalNodes>
          <leafValues>
            1.5839548408985138e-01 -1.8203549087047577e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 265 1.3017169199883938e-02</internalNodes>
          <leafValues>
            6.0267105698585510e-02 -4.8711067438125610e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 266 -2.9494015499949455e-02</internalNodes>
          <leafValues>
            -8.1485462188720703e-01 3.2259322702884674e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 -4.5675532892346382e-03</internalNodes>
          <leafValues>
            4.5756423473358154e-01 -7.0067800581455231e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 267 -1.6900969785638154e-04</internalNodes>
          <leafValues>
            2.3823353648185730e-01 -1.1569106578826904e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 -1.2281659990549088e-02</internalNodes>
          <leafValues>
            2.2331567108631134e-01 -1.2103364616632462e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 2.2538229823112488e-03</internalNodes>
          <leafValues>
            -1.7059220373630524e-01 2.6485908031463623e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 270 2.3610270023345947e-01</internalNodes>
          <leafValues>
            -5.6161783635616302e-02 4.9047383666038513e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>40</maxWeakCount>
      <stageThreshold>-1.8543548583984375e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 271 -5.9080863138660789e-04</internalNodes>
          <leafValues>
            2.0756523311138153e-01 -4.8170650005340576e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 -2.4554762244224548e-01</internalNodes>
          <leafValues>
            6.7734223604202271e-01 -1.0167858749628067e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 273 3.7229501176625490e-03</internalNodes>
          <leafValues>
            -2.1172435581684113e-01 3.3089548349380493e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 274 -5.1556392572820187e-03</internalNodes>
          <leafValues>
            4.6029302477836609e-01 -1.0976156592369080e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 275 3.2822717912495136e-03</internalNodes>
          <leafValues>
            -1.4372664690017700e-01 3.2623809576034546e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 -8.3188060671091080e-03</internalNodes>
          <leafValues>
            2.9558539390563965e-01 -1.7831526696681976e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 -8.5685644298791885e-03</internalNodes>
          <leafValues>
            3.5877165198326111e-01 -1.7488898336887360e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 -1.1433411855250597e-03</internalNodes>
          <leafValues>
            -3.8672935962677002e-01 1.0691390186548233e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 279 -5.6362617760896683e-04</internalNodes>
          <leafValues>
            2.9568246006965637e-01 -1.5228678286075592e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 8.8815186172723770e-03</internalNodes>
          <leafValues>
            -8.2387566566467285e-02 5.0052183866500854e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 -1.0063961148262024e-02</internalNodes>
          <leafValues>
            1.9347058236598969e-01 -2.2805687785148621e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 282 -1.4489283785223961e-03</internalNodes>
          <leafValues>
            2.4322213232517242e-01 -1.8672534823417664e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 283 8.8720440864562988e-02</internalNodes>
          <leafValues>
            -1.0082437843084335e-01 3.7343260645866394e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 284 9.3561327084898949e-03</internalNodes>
          <leafValues>
            8.5484340786933899e-02 -4.6197959780693054e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 285 -2.7222973294556141e-03</internalNodes>
          <leafValues>
            3.4538665413856506e-01 -1.1705918610095978e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 286 -2.5297420506831259e-05</internalNodes>
          <leafValues>
            -3.1373271346092224e-01 1.3508999347686768e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 287 -1.8366668373346329e-02</internalNodes>
          <leafValues>
            3.7867960333824158e-01 -1.0150203853845596e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 288 -5.9409404639154673e-04</internalNodes>
          <leafValues>
            1.7422427237033844e-01 -1.9219441711902618e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 289 -4.8639923334121704e-03</internalNodes>
          <leafValues>
            2.4360670149326324e-01 -1.5387549996376038e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 8.2626435905694962e-03</internalNodes>
          <leafValues>
            -9.7086742520332336e-02 3.4436765313148499e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 290 -1.6918759793043137e-02</internalNodes>
          <leafValues>
            -7.2171986103057861e-01 4.5731641352176666e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 291 1.7196307890117168e-03</internalNodes>
          <leafValues>
            9.7614139318466187e-02 -3.1848290562629700e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 292 -3.2781916670501232e-03</internalNodes>
          <leafValues>
            3.1005910038948059e-01 -1.0669191181659698e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 293 -9.9553391337394714e-03</internalNodes>
          <leafValues>
            2.2305111587047577e-01 -1.6919131577014923e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 294 3.1882438343018293e-03</internalNodes>
          <leafValues>
            -7.0244729518890381e-02 4.7723188996315002e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 295 -1.0188548185396940e-04</internalNodes>
          <leafValues>
            -2.6080724596977234e-01 1.1561484634876251e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 7.8163612633943558e-03</internalNodes>
          <leafValues>
            -6.0621745884418488e-02 5.5446022748947144e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 296 -1.1070593027397990e-03</internalNodes>
          <leafValues>
            2.6139774918556213e-01 -1.0412988066673279e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 297 8.1365212798118591e-02</internalNodes>
          <leafValues>
            3.3020041882991791e-02 -9.2906296253204346e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 298 -1.0713726282119751e-02</internalNodes>
          <leafValues>
            4.8836815357208252e-01 -6.3287250697612762e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 299 1.0534780099987984e-02</internalNodes>
          <leafValues>
            -4.1805922985076904e-02 6.0121732950210571e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 300 -2.3374509066343307e-02</internalNodes>
          <leafValues>
            3.1441754102706909e-01 -8.1346742808818817e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 301 1.5014643780887127e-02</internalNodes>
          <leafValues>
            -1.0484506189823151e-01 2.8335112333297729e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 302 1.1668093502521515e-01</internalNodes>
          <leafValues>
            5.7323180139064789e-02 -4.9790626764297485e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 303 -1.2652616016566753e-02</internalNodes>
          <leafValues>
            -2.8020280599594116e-01 1.0617885738611221e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 5.3346203640103340e-03</internalNodes>
          <leafValues>
            -6.9078095257282257e-02 4.3069040775299072e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 304 1.4256308786571026e-03</internalNodes>
          <leafValues>
            -7.2234384715557098e-02 3.6091083288192749e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 305 1.8358815577812493e-04</internalNodes>
          <leafValues>
            1.1571293324232101e-01 -2.5749269127845764e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 -1.6807898646220565e-04</internalNodes>
          <leafValues>
            1.6775329411029816e-01 -1.8533751368522644e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 307 -1.3939825817942619e-02</internalNodes>
          <leafValues>
            3.0434852838516235e-01 -9.6626535058021545e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>40</maxWeakCount>
      <stageThreshold>-2.1678557395935059e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 308 -3.0711363069713116e-03</internalNodes>
          <leafValues>
            3.4512329101562500e-01 -2.2856265306472778e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 309 -7.7503091096878052e-01</internalNodes>
          <leafValues>
            5.0207912921905518e-01 -1.0408413410186768e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 310 -6.9119594991207123e-03</internalNodes>
          <leafValues>
            3.8823854923248291e-01 -1.3304251432418823e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 311 -1.3331884983927011e-03</internalNodes>
          <leafValues>
            -4.5249199867248535e-01 1.0239926725625992e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 312 -2.5403331965208054e-03</internalNodes>
          <leafValues>
            3.0154058337211609e-01 -1.4153595268726349e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 312 3.4827918279916048e-03</internalNodes>
          <leafValues>
            -1.2208265066146851e-01 3.4608489274978638e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 313 -4.3482137843966484e-03</internalNodes>
          <leafValues>
            2.5480458140373230e-01 -1.8583840131759644e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 314 -1.7928685992956161e-02</internalNodes>
          <leafValues>
            4.1087567806243896e-01 -1.2618359923362732e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 315 -6.3964573200792074e-04</internalNodes>
          <leafValues>
            2.1375107765197754e-01 -2.3631362617015839e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 316 1.3429069658741355e-03</internalNodes>
          <leafValues>
            -1.6421428322792053e-01 2.6325094699859619e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 317 -2.1220877766609192e-02</internalNodes>
          <leafValues>
            3.2833722233772278e-01 -1.3222020864486694e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 318 5.3994432091712952e-03</internalNodes>
          <leafValues>
            -1.1972876638174057e-01 4.3158072233200073e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 319 -4.5957858674228191e-04</internalNodes>
          <leafValues>
            1.5444673597812653e-01 -2.8763484954833984e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 320 -1.6678639221936464e-03</internalNodes>
          <leafValues>
            -3.0134841799736023e-01 1.2416681647300720e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 321 -1.2128552421927452e-02</internalNodes>
          <leafValues>
            2.7436986565589905e-01 -1.3363772630691528e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 322 -2.7072243392467499e-03</internalNodes>
          <leafValues>
            2.3809212446212769e-01 -1.5147948265075684e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 323 5.6487411260604858e-02</internalNodes>
          <leafValues>
            7.0877417922019958e-02 -5.4828870296478271e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 324 3.0797515064477921e-03</internalNodes>
          <leafValues>
            -9.7302630543708801e-02 3.9790248870849609e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 325 1.0676784068346024e-01</internalNodes>
          <leafValues>
            5.5365242063999176e-02 -6.5545117855072021e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 326 1.2157916789874434e-03</internalNodes>
          <leafValues>
            -2.4199081957340240e-01 1.6770011186599731e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 327 -4.2347121052443981e-04</internalNodes>
          <leafValues>
            2.6449373364448547e-01 -1.2804137170314789e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 -1.3059242628514767e-03</internalNodes>
          <leafValues>
            1.8643629550933838e-01 -1.7514969408512115e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 328 1.7388433218002319e-02</internalNodes>
          <leafValues>
            -8.9341089129447937e-02 4.4614908099174500e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 329 -5.5789789184927940e-03</internalNodes>
          <leafValues>
            5.0810319185256958e-01 -6.0417599976062775e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 330 3.7726618349552155e-02</internalNodes>
          <leafValues>
            5.5844552814960480e-02 -5.8831501007080078e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 331 -2.5148699060082436e-03</internalNodes>
          <leafValues>
            3.5356536507606506e-01 -8.9070886373519897e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 332 9.6566881984472275e-03</internalNodes>
          <leafValues>
            -1.1402920633554459e-01 2.7925801277160645e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 333 -8.6753652431070805e-04</internalNodes>
          <leafValues>
            2.0918533205986023e-01 -1.3847060501575470e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 334 4.9568817019462585e-02</internalNodes>
          <leafValues>
            -5.8392200618982315e-02 5.1190626621246338e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 8.4707455243915319e-04</internalNodes>
          <leafValues>
            6.7135058343410492e-02 -4.1353985667228699e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 335 4.7406222438439727e-04</internalNodes>
          <leafValues>
            1.7367962002754211e-01 -1.5592792630195618e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 336 1.2639769911766052e-01</internalNodes>
          <leafValues>
            -7.3816381394863129e-02 5.1563930511474609e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 337 -1.7108799656853080e-03</internalNodes>
          <leafValues>
            1.8151268362998962e-01 -1.5516144037246704e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 338 -1.7374647781252861e-02</internalNodes>
          <leafValues>
            1.4080229401588440e-01 -1.8672668933868408e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 339 -1.4135018864180893e-04</internalNodes>
          <leafValues>
            2.1563152968883514e-01 -1.4418235421180725e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 340 8.7271779775619507e-03</internalNodes>
          <leafValues>
            -7.3533162474632263e-02 4.0466254949569702e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 341 -2.4552233517169952e-02</internalNodes>
          <leafValues>
            1.8850816786289215e-01 -1.7554114758968353e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 342 -1.4023208990693092e-02</internalNodes>
          <leafValues>
            -6.6920220851898193e-01 4.5237887650728226e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 343 -4.1061211959458888e-05</internalNodes>
          <leafValues>
            -2.4153555929660797e-01 1.1450992524623871e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 344 9.1174652334302664e-04</internalNodes>
          <leafValues>
            -1.1586087942123413e-01 2.3879690468311310e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>40</maxWeakCount>
      <stageThreshold>-2.0693545341491699e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 345 -1.6102965455502272e-03</internalNodes>
          <leafValues>
            2.6924994587898254e-01 -2.9188179969787598e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 346 4.6405275352299213e-03</internalNodes>
          <leafValues>
            -2.0670774579048157e-01 3.7804150581359863e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 347 -5.3366953507065773e-03</internalNodes>
          <leafValues>
            3.8038414716720581e-01 -1.9024586677551270e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -6.1689931154251099e-01</internalNodes>
          <leafValues>
            6.3452386856079102e-01 -6.2591888010501862e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 -4.7685327008366585e-03</internalNodes>
          <leafValues>
            4.0787130594253540e-01 -1.2363960593938828e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 349 -6.2794610857963562e-03</internalNodes>
          <leafValues>
            2.9287713766098022e-01 -1.4936593174934387e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 350 -6.5313060767948627e-03</internalNodes>
          <leafValues>
            -3.6400279402732849e-01 1.0801079124212265e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 351 -1.0257393587380648e-03</internalNodes>
          <leafValues>
            1.9682112336158752e-01 -2.4122399091720581e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 352 2.5668889284133911e-03</internalNodes>
          <leafValues>
            -1.2353382259607315e-01 3.3121186494827271e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 352 -1.4453399926424026e-03</internalNodes>
          <leafValues>
            3.0365023016929626e-01 -1.6195790469646454e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 353 5.1013976335525513e-03</internalNodes>
          <leafValues>
            -8.6972393095493317e-02 4.0624240040779114e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 354 -7.1179145015776157e-04</internalNodes>
          <leafValues>
            2.0415821671485901e-01 -2.2763770818710327e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 355 4.7048361739143729e-04</internalNodes>
          <leafValues>
            -2.0341172814369202e-01 1.6130685806274414e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 314 -2.0069757476449013e-02</internalNodes>
          <leafValues>
            3.7049070000648499e-01 -9.7978375852108002e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 356 3.0865682289004326e-02</internalNodes>
          <leafValues>
            6.4075760543346405e-02 -5.8981859683990479e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 357 -2.2857505828142166e-02</internalNodes>
          <leafValues>
            2.8927814960479736e-01 -1.2244397401809692e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 358 9.7849294543266296e-03</internalNodes>
          <leafValues>
            8.3902798593044281e-02 -4.1448658704757690e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 359 -2.5183754041790962e-04</internalNodes>
          <leafValues>
            1.8318834900856018e-01 -1.8691515922546387e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 360 2.2388426586985588e-03</internalNodes>
          <leafValues>
            -8.3909302949905396e-02 4.0690854191780090e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 361 -1.8871694337576628e-03</internalNodes>
          <leafValues>
            2.1073387563228607e-01 -1.6860407590866089e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 362 3.3738625049591064e-01</internalNodes>
          <leafValues>
            -4.9520321190357208e-02 7.2545605897903442e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 363 1.0895831882953644e-01</internalNodes>
          <leafValues>
            5.1704615354537964e-02 -6.5646380186080933e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 364 1.5992414206266403e-02</internalNodes>
          <leafValues>
            -1.1222471296787262e-01 3.6858150362968445e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 365 3.4383036196231842e-02</internalNodes>
          <leafValues>
            7.8631512820720673e-02 -5.2840089797973633e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 366 -3.8265794864855707e-04</internalNodes>
          <leafValues>
            1.6861303150653839e-01 -1.6780622303485870e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 367 -4.6382099390029907e-03</internalNodes>
          <leafValues>
            2.7432489395141602e-01 -9.5585033297538757e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 368 2.5666598230600357e-04</internalNodes>
          <leafValues>
            1.3605822622776031e-01 -2.4869960546493530e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 369 -5.4798744618892670e-02</internalNodes>
          <leafValues>
            -3.7805306911468506e-01 8.6700648069381714e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 370 -2.4169974029064178e-02</internalNodes>
          <leafValues>
            3.3061632513999939e-01 -9.8230935633182526e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 371 -5.2172923460602760e-03</internalNodes>
          <leafValues>
            2.6833558082580566e-01 -1.0076972842216492e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 372 3.0355129856616259e-03</internalNodes>
          <leafValues>
            -1.1784723401069641e-01 2.4524678289890289e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 373 3.6589186638593674e-03</internalNodes>
          <leafValues>
            -1.9408051669597626e-01 1.4588767290115356e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 374 -8.6681656539440155e-03</internalNodes>
          <leafValues>
            1.5007895231246948e-01 -1.8799459934234619e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 375 5.7775489985942841e-03</internalNodes>
          <leafValues>
            -5.3794007748365402e-02 5.8644783496856689e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 376 -2.6542127598077059e-03</internalNodes>
          <leafValues>
            2.1856893599033356e-01 -1.3146924972534180e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 377 1.9978062482550740e-04</internalNodes>
          <leafValues>
            -1.5797112882137299e-01 2.1163028478622437e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 378 -3.2359923352487385e-04</internalNodes>
          <leafValues>
            1.7099168896675110e-01 -1.5998922288417816e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 379 7.2050117887556553e-03</internalNodes>
          <leafValues>
            -8.3026625216007233e-02 3.5400563478469849e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 380 -2.5702469050884247e-02</internalNodes>
          <leafValues>
            2.7928218245506287e-01 -1.0484488308429718e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 381 -5.1815700717270374e-03</internalNodes>
          <leafValues>
            -2.1874308586120605e-01 1.3848483562469482e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>40</maxWeakCount>
      <stageThreshold>-2.3819112777709961e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 382 -1.0425074398517609e-01</internalNodes>
          <leafValues>
            6.4071577787399292e-01 -9.7579300403594971e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 383 -4.3223844841122627e-03</internalNodes>
          <leafValues>
            3.4674665331840515e-01 -1.8499560654163361e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 384 -3.1595593318343163e-03</internalNodes>
          <leafValues>
            -5.2232354879379272e-01 9.5837004482746124e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 385 -8.2352366298437119e-03</internalNodes>
          <leafValues>
            3.1975671648979187e-01 -1.5283906459808350e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 386 1.2962281703948975e-02</internalNodes>
          <leafValues>
            -1.1208996176719666e-01 4.8927617073059082e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 387 -8.0905314534902573e-03</internalNodes>
          <leafValues>
            2.7880048751831055e-01 -1.9572712481021881e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 388 -5.2202236838638783e-04</internalNodes>
          <leafValues>
            1.9968850910663605e-01 -2.8394988179206848e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 389 1.7253017053008080e-02</internalNodes>
          <leafValues>
            5.1912233233451843e-02 -7.1653437614440918e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 390 7.1156602352857590e-03</internalNodes>
          <leafValues>
            -9.9922686815261841e-02 3.8656008243560791e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 391 1.6637212829664350e-03</internalNodes>
          <leafValues>
            -1.4918951690196991e-01 2.4788011610507965e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 392 2.6552951894700527e-03</internalNodes>
          <leafValues>
            -2.0655760169029236e-01 1.8778197467327118e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 393 -5.5964803323149681e-03</internalNodes>
          <leafValues>
            2.0642806589603424e-01 -1.6430106759071350e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 394 -3.5406688693910837e-03</internalNodes>
          <leafValues>
            1.9416381418704987e-01 -2.1224611997604370e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 395 -9.1333931777626276e-04</internalNodes>
          <leafValues>
            2.1976269781589508e-01 -1.5192009508609772e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 396 -1.8475461751222610e-02</internalNodes>
          <leafValues>
            3.2181546092033386e-01 -1.1857116967439651e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 397 3.0616717413067818e-03</internalNodes>
          <leafValues>
            -1.5009365975856781e-01 2.3392452299594879e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 2.4498607963323593e-03</internalNodes>
          <leafValues>
            9.2582695186138153e-02 -3.9685761928558350e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 398 -8.1870928406715393e-02</internalNodes>
          <leafValues>
            -7.1307784318923950e-01 4.9661479890346527e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 399 3.5479515790939331e-02</internalNodes>
          <leafValues>
            -6.6920816898345947e-02 5.2090972661972046e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 400 8.0952256917953491e-02</internalNodes>
          <leafValues>
            5.0451200455427170e-02 -7.8884398937225342e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 401 -3.4796965774148703e-03</internalNodes>
          <leafValues>
            3.0122366547584534e-01 -1.0127222537994385e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 402 -1.6217275988310575e-03</internalNodes>
          <leafValues>
            -3.5097435116767883e-01 8.3415791392326355e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 403 -2.5372460484504700e-02</internalNodes>
          <leafValues>
            3.9225107431411743e-01 -8.9182250201702118e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 404 -5.6173745542764664e-04</internalNodes>
          <leafValues>
            2.4303629994392395e-01 -1.4043161273002625e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 405 -2.0023531396873295e-04</internalNodes>
          <leafValues>
            1.4115050435066223e-01 -2.3638306558132172e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 406 -4.0442729368805885e-04</internalNodes>
          <leafValues>
            2.0309604704380035e-01 -1.4551042020320892e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 407 1.1928841471672058e-02</internalNodes>
          <leafValues>
            -1.1864677071571350e-01 2.5702476501464844e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 408 -7.5573511421680450e-02</internalNodes>
          <leafValues>
            2.3049904406070709e-01 -1.5350869297981262e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 409 -1.0078197810798883e-03</internalNodes>
          <leafValues>
            2.3790273070335388e-01 -1.3809964060783386e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 410 3.3663013018667698e-03</internalNodes>
          <leafValues>
            -5.4854672402143478e-02 5.0322031974792480e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 411 9.3821249902248383e-03</internalNodes>
          <leafValues>
            6.9440528750419617e-02 -5.1197719573974609e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 412 -4.4800760224461555e-03</internalNodes>
          <leafValues>
            -5.9394633769989014e-01 4.3467346578836441e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 413 -3.1424028566107154e-04</internalNodes>
          <leafValues>
            2.2071054577827454e-01 -1.4130318164825439e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 414 -1.2789125554263592e-02</internalNodes>
          <leafValues>
            3.8622316718101501e-01 -7.1325741708278656e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 415 -2.9303781688213348e-02</internalNodes>
          <leafValues>
            2.7583599090576172e-01 -1.0793863236904144e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 416 -4.5508972834795713e-04</internalNodes>
          <leafValues>
            -3.5155493021011353e-01 1.0175713896751404e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 417 -7.5406290125101805e-04</internalNodes>
          <leafValues>
            1.5945309400558472e-01 -1.9824218750000000e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 418 1.0464899241924286e-02</internalNodes>
          <leafValues>
            -7.9092785716056824e-02 3.5349121689796448e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 419 1.2181967496871948e-01</internalNodes>
          <leafValues>
            6.1988145112991333e-02 -4.4982960820198059e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 420 -3.1311821658164263e-04</internalNodes>
          <leafValues>
            1.7381235957145691e-01 -1.5128162503242493e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>40</maxWeakCount>
      <stageThreshold>-2.1359076499938965e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 421 -2.0200046710669994e-03</internalNodes>
          <leafValues>
            2.5724402070045471e-01 -2.5485599040985107e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 422 1.4701881445944309e-02</internalNodes>
          <leafValues>
            -2.0413884520530701e-01 3.8231414556503296e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 423 3.8947439193725586e-01</internalNodes>
          <leafValues>
            -7.0984885096549988e-02 6.4572608470916748e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 424 -2.2448879480361938e-01</internalNodes>
          <leafValues>
            2.5041025876998901e-01 -1.9070979952812195e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 425 -4.9137009773403406e-04</internalNodes>
          <leafValues>
            1.8943732976913452e-01 -2.4061323702335358e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 426 -1.3955432921648026e-02</internalNodes>
          <leafValues>
            4.2847794294357300e-01 -1.0397411882877350e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 427 -1.4902248512953520e-03</internalNodes>
          <leafValues>
            -3.7933799624443054e-01 1.0777731984853745e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 428 7.3582991957664490e-02</internalNodes>
          <leafValues>
            -1.1734315007925034e-01 3.4384280443191528e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 429 -3.0945292674005032e-03</internalNodes>
          <leafValues>
            3.3766156435012817e-01 -1.3516971468925476e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 430 -5.0478230696171522e-04</internalNodes>
          <leafValues>
            1.5732792019844055e-01 -2.6105657219886780e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 431 1.2065367773175240e-03</internalNodes>
          <leafValues>
            -1.3054740428924561e-01 2.6949220895767212e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 432 -3.8479728391394019e-04</internalNodes>
          <leafValues>
            2.4453899264335632e-01 -1.4533548057079315e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 433 7.8948105510789901e-05</internalNodes>
          <leafValues>
            -2.1619871258735657e-01 1.4871582388877869e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 434 1.8679313361644745e-02</internalNodes>
          <leafValues>
            6.1035003513097763e-02 -5.0216525793075562e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 435 -5.4099801927804947e-03</internalNodes>
          <leafValues>
            2.7808696031570435e-01 -1.1913742870092392e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 436 1.2450657784938812e-02</internalNodes>
          <leafValues>
            -7.4173159897327423e-02 4.8141184449195862e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 437 -2.4910352658480406e-03</internalNodes>
          <leafValues>
            2.2262831032276154e-01 -1.4247149229049683e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 438 -4.1436115279793739e-03</internalNodes>
          <leafValues>
            2.4101532995700836e-01 -1.1454927921295166e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 439 -1.0387599468231201e-03</internalNodes>
          <leafValues>
            2.2094181180000305e-01 -1.6162931919097900e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 440 -3.9115506224334240e-03</internalNodes>
          <leafValues>
            3.3189237117767334e-01 -9.0559095144271851e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 441 -7.3739234358072281e-03</internalNodes>
          <leafValues>
            2.0626734197139740e-01 -1.5845245122909546e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 442 9.0828741667792201e-04</internalNodes>
          <leafValues>
            -1.4034765958786011e-01 2.0942604541778564e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 443 5.1104294834658504e-04</internalNodes>
          <leafValues>
            1.0386837273836136e-01 -2.8369805216789246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 444 1.6692541539669037e-03</internalNodes>
          <leafValues>
            1.8462862074375153e-01 -1.6169887781143188e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 445 -7.5098322704434395e-03</internalNodes>
          <leafValues>
            -4.4321358203887939e-01 7.6594032347202301e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 446 -7.5068493606522679e-04</internalNodes>
          <leafValues>
            2.6944109797477722e-01 -1.0997900366783142e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 447 -1.4019197225570679e-01</internalNodes>
          <leafValues>
            -9.1857463121414185e-01 3.2517682760953903e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 448 9.5625407993793488e-03</internalNodes>
          <leafValues>
            -1.1959732323884964e-01 2.3618631064891815e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 449 7.2409631684422493e-03</internalNodes>
          <leafValues>
            -8.6676903069019318e-02 3.3934032917022705e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 450 3.2401796430349350e-02</internalNodes>
          <leafValues>
            6.4138762652873993e-02 -4.4003185629844666e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 4.2129372013732791e-04</internalNodes>
          <leafValues>
            -2.1507099270820618e-01 1.2002161890268326e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 451 -1.5507901553064585e-03</internalNodes>
          <leafValues>
            1.6288779675960541e-01 -1.7640732228755951e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 452 -4.7884918749332428e-03</internalNodes>
          <leafValues>
            3.1391644477844238e-01 -1.0167097300291061e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 453 7.2549767792224884e-03</internalNodes>
          <leafValues>
            -4.4437523931264877e-02 6.6658198833465576e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 454 1.2533158995211124e-02</internalNodes>
          <leafValues>
            -9.0996660292148590e-02 2.8424033522605896e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 455 4.5165657065808773e-03</internalNodes>
          <leafValues>
            5.3576543927192688e-02 -5.8327335119247437e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 456 -5.5899746716022491e-02</internalNodes>
          <leafValues>
            3.0888736248016357e-01 -8.5209034383296967e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 457 2.8867362998425961e-03</internalNodes>
          <leafValues>
            1.0760594904422760e-01 -2.9742500185966492e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 458 3.7686803936958313e-01</internalNodes>
          <leafValues>
            -4.4298410415649414e-02 6.3274830579757690e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 459 -2.8972294181585312e-02</internalNodes>
          <leafValues>
            -4.7978937625885010e-01 6.1109255999326706e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>40</maxWeakCount>
      <stageThreshold>-2.5818068981170654e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 460 -1.4618431450799108e-03</internalNodes>
          <leafValues>
            2.6392215490341187e-01 -2.4766480922698975e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 461 -7.5509738922119141e-01</internalNodes>
          <leafValues>
            7.3336350917816162e-01 -7.9215370118618011e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 462 -4.6127797104418278e-03</internalNodes>
          <leafValues>
            2.8098112344741821e-01 -1.4895267784595490e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 463 7.9024247825145721e-03</internalNodes>
          <leafValues>
            -1.8234187364578247e-01 2.9164105653762817e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 464 -1.4560285490006208e-04</internalNodes>
          <leafValues>
            -2.8967362642288208e-01 1.4693012833595276e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 465 2.3325523361563683e-03</internalNodes>
          <leafValues>
            1.0220938175916672e-01 -4.8331657052040100e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 466 -1.0429337620735168e-02</internalNodes>
          <leafValues>
            3.5704928636550903e-01 -1.2414045631885529e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 467 -5.3934948518872261e-03</internalNodes>
          <leafValues>
            -3.7538874149322510e-01 1.0439445823431015e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 468 3.4558255225419998e-02</internalNodes>
          <leafValues>
            5.8072380721569061e-02 -5.7122623920440674e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 469 -1.3799685984849930e-03</internalNodes>
          <leafValues>
            3.9166903495788574e-01 -9.4137020409107208e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 470 -2.9426913242787123e-03</internalNodes>
          <leafValues>
            3.3679115772247314e-01 -1.0523379594087601e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 471 3.7914244458079338e-03</internalNodes>
          <leafValues>
            -1.2618429958820343e-01 2.3330691456794739e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 1.0321098379790783e-03</internalNodes>
          <leafValues>
            -1.6196337342262268e-01 2.3717138171195984e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 472 3.0920773744583130e-01</internalNodes>
          <leafValues>
            -8.1226684153079987e-02 4.9869781732559204e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 473 -3.7924316711723804e-03</internalNodes>
          <leafValues>
            2.5193539261817932e-01 -1.2328499555587769e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 474 1.4134259894490242e-02</internalNodes>
          <leafValues>
            5.8655630797147751e-02 -4.9409404397010803e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 475 1.5469095669686794e-03</internalNodes>
          <leafValues>
            -1.2073231488466263e-01 2.4958066642284393e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 476 6.0668969526886940e-03</internalNodes>
          <leafValues>
            -9.6362285315990448e-02 3.0901664495468140e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 477 2.0158186554908752e-02</internalNodes>
          <leafValues>
            4.5264989137649536e-02 -7.2799050807952881e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 478 1.2994077056646347e-02</internalNodes>
          <leafValues>
            -7.3552720248699188e-02 4.6377646923065186e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 479 2.4900978431105614e-02</internalNodes>
          <leafValues>
            7.6167210936546326e-02 -4.9782848358154297e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 420 -2.8943171491846442e-04</internalNodes>
          <leafValues>
            1.7174103856086731e-01 -1.6984805464744568e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 480 -6.2849149107933044e-03</internalNodes>
          <leafValues>
            3.0104929208755493e-01 -9.5624029636383057e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 481 -1.5596461016684771e-03</internalNodes>
          <leafValues>
            -3.6881202459335327e-01 9.1103516519069672e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 482 -2.4909612257033587e-03</internalNodes>
          <leafValues>
            4.8884719610214233e-01 -5.8975480496883392e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 483 1.3314592838287354e-01</internalNodes>
          <leafValues>
            3.4493885934352875e-02 -8.4769475460052490e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 484 1.3291037175804377e-03</internalNodes>
          <leafValues>
            -1.2355177104473114e-01 2.3173870146274567e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 485 1.1065193684771657e-03</internalNodes>
          <leafValues>
            1.1590811610221863e-01 -2.5834187865257263e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 486 1.5570349059998989e-03</internalNodes>
          <leafValues>
            -1.1839644610881805e-01 2.2264634072780609e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 487 4.2530898936092854e-03</internalNodes>
          <leafValues>
            -1.1880487948656082e-01 2.6645043492317200e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 488 1.5665946900844574e-01</internalNodes>
          <leafValues>
            3.2444033771753311e-02 -7.8248828649520874e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 489 8.4311012178659439e-03</internalNodes>
          <leafValues>
            -1.1985980719327927e-01 2.2015310823917389e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 490 -1.1162095703184605e-02</internalNodes>
          <leafValues>
            -6.6909646987915039e-01 3.9915401488542557e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 491 5.4951561614871025e-03</internalNodes>
          <leafValues>
            -1.1980034410953522e-01 2.1712417900562286e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 492 -1.2381834676489234e-03</internalNodes>
          <leafValues>
            2.0635358989238739e-01 -1.2405461072921753e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 493 1.0114647739101201e-04</internalNodes>
          <leafValues>
            1.3166195154190063e-01 -2.1922779083251953e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 494 -2.4094391614198685e-02</internalNodes>
          <leafValues>
            7.3711371421813965e-01 -3.3669769763946533e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 495 -1.5319094061851501e-01</internalNodes>
          <leafValues>
            3.8177481293678284e-01 -5.6948222219944000e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 496 7.6980693847872317e-05</internalNodes>
          <leafValues>
            1.0730894654989243e-01 -2.5855168700218201e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 497 1.4349087141454220e-03</internalNodes>
          <leafValues>
            -1.3099823892116547e-01 1.8911845982074738e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>40</maxWeakCount>
      <stageThreshold>-2.8229846954345703e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 460 -7.3570734821259975e-04</internalNodes>
          <leafValues>
            2.1595066785812378e-01 -3.1162726879119873e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 498 -6.9238257408142090e-01</internalNodes>
          <leafValues>
            6.2805432081222534e-01 -7.4387811124324799e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 499 7.1210987865924835e-02</internalNodes>
          <leafValues>
            8.4436267614364624e-02 -5.9059000015258789e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 500 -3.5589404404163361e-02</internalNodes>
          <leafValues>
            -5.2968841791152954e-01 8.0294214189052582e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 501 -1.2333634309470654e-02</internalNodes>
          <leafValues>
            4.0397992730140686e-01 -1.1968018859624863e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 502 -1.2706108391284943e-03</internalNodes>
          <leafValues>
            2.0504334568977356e-01 -2.4851137399673462e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 503 1.5292459866032004e-03</internalNodes>
          <leafValues>
            -1.8068678677082062e-01 2.7789050340652466e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 504 -7.6174736022949219e-04</internalNodes>
          <leafValues>
            2.4297662079334259e-01 -2.1449707448482513e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 505 -4.5737233012914658e-03</internalNodes>
          <leafValues>
            3.2373866438865662e-01 -1.1066289991140366e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 506 -1.8370620906352997e-02</internalNodes>
          <leafValues>
            2.2253814339637756e-01 -1.7419914901256561e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 507 -1.1802737135440111e-03</internalNodes>
          <leafValues>
            2.1676318347454071e-01 -1.6883397102355957e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 508 -1.2595690786838531e-03</internalNodes>
          <leafValues>
            -5.1905351877212524e-01 7.2880454361438751e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 509 6.1732390895485878e-03</internalNodes>
          <leafValues>
            -6.9902442395687103e-02 4.8806774616241455e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 510 4.6197697520256042e-03</internalNodes>
          <leafValues>
            -1.2164702266454697e-01 2.4237555265426636e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 511 1.8906533718109131e-01</internalNodes>
          <leafValues>
            -7.8069038689136505e-02 3.9422243833541870e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 512 -2.4141897447407246e-03</internalNodes>
          <leafValues>
            1.8674373626708984e-01 -1.9505444169044495e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 513 -3.8582183420658112e-02</internalNodes>
          <leafValues>
            2.3583841323852539e-01 -1.4173302054405212e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 514 1.4587806072086096e-03</internalNodes>
          <leafValues>
            -1.2107776105403900e-01 3.1061619520187378e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 515 2.2962745279073715e-02</internalNodes>
          <leafValues>
            4.1071489453315735e-02 -8.5713994503021240e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 516 -3.5871096770279109e-05</internalNodes>
          <leafValues>
            1.4726562798023224e-01 -1.9191524386405945e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 517 6.0848835855722427e-03</internalNodes>
          <leafValues>
            -6.2290936708450317e-02 5.0045275688171387e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 518 2.1612145006656647e-02</internalNodes>
          <leafValues>
            5.4719947278499603e-02 -5.9655028581619263e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 519 -2.7007779479026794e-01</internalNodes>
          <leafValues>
            -7.2675293684005737e-01 3.4511134028434753e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 520 -5.5026547051966190e-03</internalNodes>
          <leafValues>
            -2.9043215513229370e-01 9.3547061085700989e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 521 -2.0844617392867804e-04</internalNodes>
          <leafValues>
            2.7094611525535583e-01 -1.0719200968742371e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 522 -2.2614447399973869e-02</internalNodes>
          <leafValues>
            2.6063677668571472e-01 -1.0183580219745636e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 523 -5.1024882122874260e-04</internalNodes>
          <leafValues>
            1.2151847779750824e-01 -2.3216074705123901e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 524 -7.9352678731083870e-03</internalNodes>
          <leafValues>
            2.5113001465797424e-01 -1.2907327711582184e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 525 -7.5219001155346632e-04</internalNodes>
          <leafValues>
            -3.3225616812705994e-01 9.1403268277645111e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 526 -1.7601517029106617e-03</internalNodes>
          <leafValues>
            3.1093072891235352e-01 -9.5078028738498688e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 527 -1.2200162746012211e-03</internalNodes>
          <leafValues>
            2.5196966528892517e-01 -1.0602485388517380e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 528 7.2190276114270091e-04</internalNodes>
          <leafValues>
            -1.0746384412050247e-01 2.7192786335945129e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 529 1.3236049562692642e-02</internalNodes>
          <leafValues>
            6.4985811710357666e-02 -4.3391239643096924e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 530 -1.1333029717206955e-02</internalNodes>
          <leafValues>
            4.9512365460395813e-01 -6.4473509788513184e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 531 1.4615603140555322e-04</internalNodes>
          <leafValues>
            9.9389836192131042e-02 -3.1628540158271790e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 532 8.3239138126373291e-02</internalNodes>
          <leafValues>
            2.7222253382205963e-02 -8.3714085817337036e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 533 2.6356237009167671e-02</internalNodes>
          <leafValues>
            -9.7351610660552979e-02 2.8308042883872986e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 534 -1.2973565608263016e-02</internalNodes>
          <leafValues>
            2.9810550808906555e-01 -8.5414379835128784e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 535 -9.2573851346969604e-02</internalNodes>
          <leafValues>
            -8.8485783338546753e-01 3.5364855080842972e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 536 -5.0931088626384735e-03</internalNodes>
          <leafValues>
            -3.6712896823883057e-01 5.8254975825548172e-02</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          3 19 19 6 -1.</_>
        <_>
          3 22 19 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 4 14 -1.</_>
        <_>
          15 17 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 1 4 9 -1.</_>
        <_>
          23 1 2 9 2.</_></rects>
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
          7 23 18 2 -1.</_>
        <_>
          16 23 9 2 2.</_></rects>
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
          0 0 21 12 -1.</_>
        <_>
          0 6 21 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 4 8 -1.</_>
        <_>
          2 6 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 5 14 -1.</_>
        <_>
          5 17 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 18 6 -1.</_>
        <_>
          2 16 18 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 5 3 -1.</_>
        <_>
          8 13 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 6 9 -1.</_>
        <_>
          2 5 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 24 15 -1.</_>
        <_>
          13 7 12 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 4 5 -1.</_>
        <_>
          3 0 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 4 13 -1.</_>
        <_>
          3 2 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 19 4 -1.</_>
        <_>
          1 8 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 23 14 -1.</_>
        <_>
          2 10 23 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 9 2 -1.</_>
        <_>
          15 11 9 1 2.</_></rects>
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
          4 0 8 6 -1.</_>
        <_>
          8 0 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 12 4 12 -1.</_>
        <_>
          20 16 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 21 12 -1.</_>
        <_>
          8 13 7 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 15 12 5 -1.</_>
        <_>
          16 15 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 16 18 4 -1.</_>
        <_>
          12 16 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 19 13 6 -1.</_>
        <_>
          9 22 13 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 21 22 4 -1.</_>
        <_>
          2 23 22 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 12 2 -1.</_>
        <_>
          16 12 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 2 6 1 -1.</_>
        <_>
          21 2 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 8 2 6 -1.</_>
        <_>
          17 11 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 5 3 4 -1.</_>
        <_>
          22 5 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 12 10 -1.</_>
        <_>
          3 1 6 5 2.</_>
        <_>
          9 6 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 20 21 2 -1.</_>
        <_>
          2 21 21 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 1 3 24 -1.</_>
        <_>
          18 9 3 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 14 6 -1.</_>
        <_>
          6 17 14 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 19 6 6 -1.</_>
        <_>
          19 22 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 8 14 -1.</_>
        <_>
          7 16 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 24 20 1 -1.</_>
        <_>
          10 24 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 19 14 5 -1.</_>
        <_>
          17 19 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 6 16 -1.</_>
        <_>
          3 1 3 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 12 20 -1.</_>
        <_>
          12 2 6 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 6 10 -1.</_>
        <_>
          3 6 3 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 16 6 -1.</_>
        <_>
          2 17 16 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 12 9 -1.</_>
        <_>
          15 13 4 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 22 20 -1.</_>
        <_>
          13 3 11 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 21 2 -1.</_>
        <_>
          7 8 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 14 8 -1.</_>
        <_>
          10 7 14 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 5 7 8 -1.</_>
        <_>
          12 9 7 4 2.</_></rects>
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
          0 17 11 2 -1.</_>
        <_>
          0 18 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 12 2 -1.</_>
        <_>
          13 12 6 1 2.</_>
        <_>
          19 13 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 24 14 1 -1.</_>
        <_>
          17 24 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 4 6 -1.</_>
        <_>
          5 0 2 6 2.</_></rects>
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
          0 4 4 12 -1.</_>
        <_>
          0 4 2 6 2.</_>
        <_>
          2 10 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 15 13 -1.</_>
        <_>
          7 11 5 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 19 7 6 -1.</_>
        <_>
          13 22 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 6 6 -1.</_>
        <_>
          2 13 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 23 12 2 -1.</_>
        <_>
          6 23 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 5 2 -1.</_>
        <_>
          2 15 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 16 5 -1.</_>
        <_>
          8 19 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 21 3 4 -1.</_>
        <_>
          10 23 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 5 3 20 -1.</_>
        <_>
          12 5 1 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 13 6 9 -1.</_>
        <_>
          4 13 3 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 18 5 6 -1.</_>
        <_>
          7 21 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 12 2 -1.</_>
        <_>
          18 1 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 5 12 -1.</_>
        <_>
          4 8 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 6 17 -1.</_>
        <_>
          14 2 2 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 5 5 9 -1.</_>
        <_>
          18 8 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 4 8 -1.</_>
        <_>
          10 0 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 18 1 -1.</_>
        <_>
          12 2 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 8 14 -1.</_>
        <_>
          16 0 4 7 2.</_>
        <_>
          20 7 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 18 2 -1.</_>
        <_>
          4 8 18 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 2 15 -1.</_>
        <_>
          2 10 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 10 18 -1.</_>
        <_>
          8 16 10 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 24 5 -1.</_>
        <_>
          8 18 8 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 5 16 -1.</_>
        <_>
          6 17 5 8 2.</_></rects>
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
          24 0 1 10 -1.</_>
        <_>
          24 5 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 16 7 4 -1.</_>
        <_>
          8 18 7 2 2.</_></rects>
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
          0 5 4 10 -1.</_>
        <_>
          0 5 2 5 2.</_>
        <_>
          2 10 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 22 16 3 -1.</_>
        <_>
          16 22 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 21 3 -1.</_>
        <_>
          3 10 21 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 21 6 -1.</_>
        <_>
          10 16 7 2 9.</_></rects>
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
          0 20 22 3 -1.</_>
        <_>
          11 20 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 19 24 -1.</_>
        <_>
          2 9 19 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 12 4 -1.</_>
        <_>
          1 8 6 2 2.</_>
        <_>
          7 10 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 12 19 -1.</_>
        <_>
          13 3 6 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 9 4 -1.</_>
        <_>
          16 7 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 12 18 -1.</_>
        <_>
          5 2 4 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 2 15 -1.</_>
        <_>
          2 3 1 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 24 9 -1.</_>
        <_>
          9 11 8 3 9.</_></rects>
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
          11 2 4 23 -1.</_>
        <_>
          13 2 2 23 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 10 12 -1.</_>
        <_>
          8 17 10 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 15 6 6 -1.</_>
        <_>
          20 15 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 15 6 -1.</_>
        <_>
          14 9 5 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 17 2 8 -1.</_>
        <_>
          2 17 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 22 20 -1.</_>
        <_>
          2 13 22 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 6 3 -1.</_>
        <_>
          3 1 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 10 2 -1.</_>
        <_>
          6 6 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 7 6 -1.</_>
        <_>
          7 5 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 15 3 6 -1.</_>
        <_>
          19 18 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 12 18 -1.</_>
        <_>
          5 1 6 9 2.</_>
        <_>
          11 10 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 4 2 -1.</_>
        <_>
          17 0 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 15 9 -1.</_>
        <_>
          12 13 5 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 21 24 -1.</_>
        <_>
          0 9 21 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 16 12 4 -1.</_>
        <_>
          12 16 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 10 2 -1.</_>
        <_>
          9 1 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 3 18 -1.</_>
        <_>
          1 7 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 8 15 -1.</_>
        <_>
          13 15 8 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 18 4 -1.</_>
        <_>
          6 0 6 4 3.</_></rects>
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
          11 20 14 4 -1.</_>
        <_>
          18 20 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 21 14 4 -1.</_>
        <_>
          2 23 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 12 1 -1.</_>
        <_>
          7 2 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 9 3 16 -1.</_>
        <_>
          13 17 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 16 7 6 -1.</_>
        <_>
          5 19 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 21 15 -1.</_>
        <_>
          4 14 21 5 3.</_></rects>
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
          9 4 13 12 -1.</_>
        <_>
          9 8 13 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 10 12 -1.</_>
        <_>
          12 9 5 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 4 6 13 -1.</_>
        <_>
          22 4 3 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 16 18 -1.</_>
        <_>
          10 2 8 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 21 6 -1.</_>
        <_>
          0 11 21 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 21 24 1 -1.</_>
        <_>
          12 21 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 18 13 6 -1.</_>
        <_>
          11 21 13 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 21 7 -1.</_>
        <_>
          7 3 7 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 10 19 -1.</_>
        <_>
          14 4 5 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 2 6 -1.</_>
        <_>
          11 6 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 8 3 -1.</_>
        <_>
          4 1 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 19 12 -1.</_>
        <_>
          2 17 19 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 7 18 -1.</_>
        <_>
          13 6 7 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 21 6 -1.</_>
        <_>
          8 12 7 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 12 1 -1.</_>
        <_>
          19 0 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 14 12 -1.</_>
        <_>
          11 1 7 6 2.</_>
        <_>
          18 7 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 8 20 -1.</_>
        <_>
          9 1 4 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 14 1 -1.</_>
        <_>
          7 0 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 1 4 16 -1.</_>
        <_>
          19 1 2 8 2.</_>
        <_>
          21 9 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 24 18 1 -1.</_>
        <_>
          16 24 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 5 3 -1.</_>
        <_>
          6 12 5 1 3.</_></rects>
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
          2 17 17 6 -1.</_>
        <_>
          2 20 17 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 13 12 -1.</_>
        <_>
          9 19 13 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 10 9 -1.</_>
        <_>
          15 0 5 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 14 9 6 -1.</_>
        <_>
          11 17 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 24 2 1 -1.</_>
        <_>
          7 24 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 9 15 -1.</_>
        <_>
          7 10 3 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 11 6 -1.</_>
        <_>
          11 9 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 8 2 -1.</_>
        <_>
          7 5 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 15 3 -1.</_>
        <_>
          5 7 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 21 14 4 -1.</_>
        <_>
          13 21 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 20 10 4 -1.</_>
        <_>
          19 20 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 12 3 -1.</_>
        <_>
          6 18 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 12 1 10 -1.</_>
        <_>
          19 17 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 15 22 6 -1.</_>
        <_>
          3 18 22 3 2.</_></rects>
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
          0 0 4 15 -1.</_>
        <_>
          0 5 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 7 6 2 -1.</_>
        <_>
          22 7 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 22 8 -1.</_>
        <_>
          0 8 11 4 2.</_>
        <_>
          11 12 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 18 20 -1.</_>
        <_>
          13 2 9 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 24 9 -1.</_>
        <_>
          13 16 12 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 6 4 -1.</_>
        <_>
          5 0 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 9 3 -1.</_>
        <_>
          9 16 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 2 6 12 -1.</_>
        <_>
          18 2 3 6 2.</_>
        <_>
          21 8 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 10 1 -1.</_>
        <_>
          17 0 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 15 14 -1.</_>
        <_>
          6 0 5 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 21 23 4 -1.</_>
        <_>
          2 23 23 2 2.</_></rects>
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
          0 13 6 12 -1.</_>
        <_>
          0 17 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 18 18 7 -1.</_>
        <_>
          11 18 9 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 22 4 -1.</_>
        <_>
          13 14 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 18 9 -1.</_>
        <_>
          13 10 6 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 12 2 -1.</_>
        <_>
          3 5 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 10 9 -1.</_>
        <_>
          12 6 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 2 9 -1.</_>
        <_>
          7 4 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 9 2 -1.</_>
        <_>
          1 12 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 12 3 -1.</_>
        <_>
          8 13 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 5 14 -1.</_>
        <_>
          9 17 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 14 6 -1.</_>
        <_>
          8 20 14 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 21 18 -1.</_>
        <_>
          10 13 7 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 19 4 -1.</_>
        <_>
          1 17 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 12 17 -1.</_>
        <_>
          7 6 4 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 3 3 -1.</_>
        <_>
          4 14 3 1 3.</_></rects>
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
          3 1 8 5 -1.</_>
        <_>
          7 1 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 13 2 -1.</_>
        <_>
          6 1 13 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 18 9 -1.</_>
        <_>
          9 8 6 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 1 2 18 -1.</_>
        <_>
          20 1 1 9 2.</_>
        <_>
          21 10 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 16 14 -1.</_>
        <_>
          8 11 8 7 2.</_>
        <_>
          16 18 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 22 18 2 -1.</_>
        <_>
          14 22 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 11 2 6 -1.</_>
        <_>
          24 11 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 18 14 6 -1.</_>
        <_>
          5 21 14 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 8 14 -1.</_>
        <_>
          3 18 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 15 13 6 -1.</_>
        <_>
          2 18 13 3 2.</_></rects>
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
          5 22 20 2 -1.</_>
        <_>
          15 22 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 16 9 -1.</_>
        <_>
          5 16 16 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 8 8 4 -1.</_>
        <_>
          17 8 4 2 2.</_>
        <_>
          21 10 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 18 15 6 -1.</_>
        <_>
          13 18 5 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 3 4 16 -1.</_>
        <_>
          21 3 2 8 2.</_>
        <_>
          23 11 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 10 14 -1.</_>
        <_>
          10 11 5 7 2.</_>
        <_>
          15 18 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 4 -1.</_>
        <_>
          2 0 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 4 15 -1.</_>
        <_>
          2 3 2 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 20 18 -1.</_>
        <_>
          5 12 20 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 22 3 -1.</_>
        <_>
          1 13 22 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 18 14 2 -1.</_>
        <_>
          8 18 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 19 4 -1.</_>
        <_>
          2 9 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 5 12 6 -1.</_>
        <_>
          12 8 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 24 12 1 -1.</_>
        <_>
          17 24 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 21 6 -1.</_>
        <_>
          8 11 7 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 2 20 -1.</_>
        <_>
          1 2 1 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 3 4 8 -1.</_>
        <_>
          17 7 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 8 12 -1.</_>
        <_>
          0 1 4 6 2.</_>
        <_>
          4 7 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 12 9 -1.</_>
        <_>
          13 13 4 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 12 9 -1.</_>
        <_>
          12 13 4 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 17 21 -1.</_>
        <_>
          5 11 17 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 15 15 10 -1.</_>
        <_>
          8 20 15 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 8 5 -1.</_>
        <_>
          5 2 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 9 18 -1.</_>
        <_>
          16 6 3 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 7 10 -1.</_>
        <_>
          2 14 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 18 14 3 -1.</_>
        <_>
          8 18 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 11 5 2 -1.</_>
        <_>
          13 12 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 14 19 -1.</_>
        <_>
          13 2 7 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 21 1 -1.</_>
        <_>
          9 8 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 16 6 -1.</_>
        <_>
          3 6 8 3 2.</_>
        <_>
          11 9 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 12 7 -1.</_>
        <_>
          13 10 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 22 10 3 -1.</_>
        <_>
          14 22 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 21 11 4 -1.</_>
        <_>
          14 23 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 14 9 6 -1.</_>
        <_>
          19 14 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 6 25 -1.</_>
        <_>
          19 0 2 25 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 11 7 3 -1.</_>
        <_>
          17 12 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 22 14 3 -1.</_>
        <_>
          18 22 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 10 2 14 -1.</_>
        <_>
          17 17 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 6 10 -1.</_>
        <_>
          13 20 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 12 2 -1.</_>
        <_>
          19 0 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 4 6 8 -1.</_>
        <_>
          19 4 3 4 2.</_>
        <_>
          22 8 3 4 2.</_></rects>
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
          4 10 16 15 -1.</_>
        <_>
          12 10 8 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 7 6 -1.</_>
        <_>
          8 9 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 6 1 -1.</_>
        <_>
          3 0 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 16 10 -1.</_>
        <_>
          8 14 8 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 2 12 -1.</_>
        <_>
          3 17 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 4 8 -1.</_>
        <_>
          2 8 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 15 15 -1.</_>
        <_>
          5 4 5 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 12 21 -1.</_>
        <_>
          14 3 6 21 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 21 10 -1.</_>
        <_>
          7 3 7 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 7 10 -1.</_>
        <_>
          0 19 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 21 16 1 -1.</_>
        <_>
          9 21 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 0 2 20 -1.</_>
        <_>
          22 0 1 10 2.</_>
        <_>
          23 10 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 8 1 -1.</_>
        <_>
          13 2 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 11 3 -1.</_>
        <_>
          4 13 11 1 3.</_></rects>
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
          12 7 11 9 -1.</_>
        <_>
          12 10 11 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 15 12 -1.</_>
        <_>
          12 16 5 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 6 4 -1.</_>
        <_>
          6 4 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 18 18 -1.</_>
        <_>
          13 6 6 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 22 8 -1.</_>
        <_>
          0 13 22 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 21 10 2 -1.</_>
        <_>
          20 21 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 5 14 -1.</_>
        <_>
          5 8 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 2 18 -1.</_>
        <_>
          0 9 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 6 12 -1.</_>
        <_>
          0 1 3 6 2.</_>
        <_>
          3 7 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 15 2 -1.</_>
        <_>
          7 7 15 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 20 4 4 -1.</_>
        <_>
          16 22 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 6 13 -1.</_>
        <_>
          9 8 3 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 8 12 -1.</_>
        <_>
          11 7 4 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 15 1 3 -1.</_>
        <_>
          8 16 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 14 18 -1.</_>
        <_>
          11 6 7 9 2.</_>
        <_>
          18 15 7 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 8 20 -1.</_>
        <_>
          15 3 4 10 2.</_>
        <_>
          19 13 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 17 18 -1.</_>
        <_>
          8 12 17 6 3.</_></rects>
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
          8 0 7 24 -1.</_>
        <_>
          8 8 7 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 6 11 -1.</_>
        <_>
          4 12 3 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 6 6 8 -1.</_>
        <_>
          19 6 3 4 2.</_>
        <_>
          22 10 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 12 2 12 -1.</_>
        <_>
          20 18 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 15 12 10 -1.</_>
        <_>
          4 20 12 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 6 15 -1.</_>
        <_>
          1 14 6 5 3.</_></rects>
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
          1 8 4 11 -1.</_>
        <_>
          3 8 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 7 6 -1.</_>
        <_>
          14 7 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 8 15 -1.</_>
        <_>
          1 8 8 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 3 4 8 -1.</_>
        <_>
          23 3 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 9 21 -1.</_>
        <_>
          11 11 9 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 12 5 -1.</_>
        <_>
          11 13 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 4 12 -1.</_>
        <_>
          2 4 2 6 2.</_>
        <_>
          4 10 2 6 2.</_></rects>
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
          1 13 16 12 -1.</_>
        <_>
          1 17 16 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 20 10 4 -1.</_>
        <_>
          7 22 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 24 9 -1.</_>
        <_>
          8 13 8 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 8 7 -1.</_>
        <_>
          11 11 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 20 22 1 -1.</_>
        <_>
          14 20 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 22 2 -1.</_>
        <_>
          0 4 22 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 20 9 -1.</_>
        <_>
          2 10 20 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 10 2 -1.</_>
        <_>
          4 8 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 4 2 -1.</_>
        <_>
          5 2 2 2 2.</_></rects>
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
          9 3 14 10 -1.</_>
        <_>
          9 3 7 5 2.</_>
        <_>
          16 8 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 4 2 6 -1.</_>
        <_>
          15 6 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 10 4 -1.</_>
        <_>
          11 0 5 2 2.</_>
        <_>
          16 2 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 22 10 -1.</_>
        <_>
          3 7 11 5 2.</_>
        <_>
          14 12 11 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 18 12 -1.</_>
        <_>
          6 6 9 6 2.</_>
        <_>
          15 12 9 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 18 19 -1.</_>
        <_>
          13 3 9 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 10 20 -1.</_>
        <_>
          13 0 5 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 11 2 3 -1.</_>
        <_>
          16 12 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 12 1 -1.</_>
        <_>
          18 3 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 5 6 -1.</_>
        <_>
          12 8 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 22 4 -1.</_>
        <_>
          2 2 22 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 21 17 4 -1.</_>
        <_>
          6 23 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 24 24 -1.</_>
        <_>
          9 8 8 8 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 8 8 -1.</_>
        <_>
          6 19 8 4 2.</_></rects>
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
          0 0 4 18 -1.</_>
        <_>
          0 0 2 9 2.</_>
        <_>
          2 9 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 5 2 15 -1.</_>
        <_>
          22 10 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 12 12 -1.</_>
        <_>
          3 16 12 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 9 6 -1.</_>
        <_>
          8 20 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 1 14 -1.</_>
        <_>
          7 17 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 23 8 -1.</_>
        <_>
          2 13 23 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 3 8 -1.</_>
        <_>
          15 9 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 20 14 3 -1.</_>
        <_>
          17 20 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 20 22 2 -1.</_>
        <_>
          11 20 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 22 4 -1.</_>
        <_>
          3 4 22 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 4 9 -1.</_>
        <_>
          1 10 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 14 18 -1.</_>
        <_>
          13 4 7 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 6 4 -1.</_>
        <_>
          2 8 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 15 15 -1.</_>
        <_>
          5 0 5 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 8 4 -1.</_>
        <_>
          4 0 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 2 3 -1.</_>
        <_>
          7 13 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 12 10 -1.</_>
        <_>
          0 0 6 5 2.</_>
        <_>
          6 5 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 23 2 -1.</_>
        <_>
          2 14 23 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 12 16 -1.</_>
        <_>
          4 8 6 8 2.</_>
        <_>
          10 16 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 16 10 3 -1.</_>
        <_>
          13 17 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 12 7 12 -1.</_>
        <_>
          16 16 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 3 6 2 -1.</_>
        <_>
          22 3 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 16 5 -1.</_>
        <_>
          17 1 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 18 18 -1.</_>
        <_>
          12 13 6 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 18 12 -1.</_>
        <_>
          4 12 18 4 3.</_></rects>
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
          0 4 18 18 -1.</_>
        <_>
          0 10 18 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 2 6 -1.</_>
        <_>
          14 3 1 3 2.</_>
        <_>
          15 6 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 3 9 6 -1.</_>
        <_>
          16 6 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 15 12 -1.</_>
        <_>
          15 6 5 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 8 8 -1.</_>
        <_>
          6 9 4 4 2.</_>
        <_>
          10 13 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 12 3 -1.</_>
        <_>
          9 2 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 7 3 -1.</_>
        <_>
          12 12 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 21 16 4 -1.</_>
        <_>
          0 23 16 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 9 2 16 -1.</_>
        <_>
          17 17 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 3 6 10 -1.</_>
        <_>
          21 3 3 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 3 10 -1.</_>
        <_>
          10 16 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 6 12 12 -1.</_>
        <_>
          13 6 6 6 2.</_>
        <_>
          19 12 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 20 20 5 -1.</_>
        <_>
          11 20 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 10 3 -1.</_>
        <_>
          19 1 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 4 14 -1.</_>
        <_>
          1 4 2 7 2.</_>
        <_>
          3 11 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 3 8 -1.</_>
        <_>
          8 8 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 12 12 -1.</_>
        <_>
          8 10 4 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 15 4 8 -1.</_>
        <_>
          4 15 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 10 17 -1.</_>
        <_>
          15 6 5 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 18 18 -1.</_>
        <_>
          7 7 9 9 2.</_>
        <_>
          16 16 9 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 3 2 15 -1.</_>
        <_>
          23 8 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 17 6 4 -1.</_>
        <_>
          17 19 6 2 2.</_></rects>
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
          6 9 13 12 -1.</_>
        <_>
          6 13 13 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 19 18 -1.</_>
        <_>
          4 12 19 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 15 15 -1.</_>
        <_>
          5 1 5 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 8 9 -1.</_>
        <_>
          4 4 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 10 18 -1.</_>
        <_>
          11 2 5 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 20 18 2 -1.</_>
        <_>
          3 21 18 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 12 8 -1.</_>
        <_>
          8 1 6 4 2.</_>
        <_>
          14 5 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 16 1 -1.</_>
        <_>
          15 2 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 24 8 -1.</_>
        <_>
          13 11 12 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 20 10 -1.</_>
        <_>
          4 5 10 5 2.</_>
        <_>
          14 10 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 11 7 12 -1.</_>
        <_>
          17 15 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 14 8 -1.</_>
        <_>
          8 8 7 4 2.</_>
        <_>
          15 12 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 17 21 5 -1.</_>
        <_>
          11 17 7 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 7 15 -1.</_>
        <_>
          1 8 7 5 3.</_></rects>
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
          11 3 12 6 -1.</_>
        <_>
          15 5 4 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 5 2 -1.</_>
        <_>
          2 4 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 7 6 -1.</_>
        <_>
          10 12 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 6 6 -1.</_>
        <_>
          8 11 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 0 1 24 -1.</_>
        <_>
          21 8 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 16 22 6 -1.</_>
        <_>
          13 16 11 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 3 24 -1.</_>
        <_>
          10 8 3 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 15 8 8 -1.</_>
        <_>
          8 19 8 4 2.</_></rects>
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
          2 11 15 12 -1.</_>
        <_>
          2 15 15 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 11 6 -1.</_>
        <_>
          1 11 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 18 9 -1.</_>
        <_>
          8 11 6 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 20 12 4 -1.</_>
        <_>
          13 22 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 10 6 -1.</_>
        <_>
          15 12 5 6 2.</_></rects>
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
          1 6 6 16 -1.</_>
        <_>
          1 6 3 8 2.</_>
        <_>
          4 14 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 8 6 -1.</_>
        <_>
          4 1 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 21 12 -1.</_>
        <_>
          2 13 21 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 0 1 18 -1.</_>
        <_>
          22 6 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 6 6 -1.</_>
        <_>
          6 17 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 16 14 -1.</_>
        <_>
          9 7 8 7 2.</_>
        <_>
          17 14 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 12 14 -1.</_>
        <_>
          12 6 6 7 2.</_>
        <_>
          18 13 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 8 20 -1.</_>
        <_>
          18 1 4 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 12 14 -1.</_>
        <_>
          13 10 6 7 2.</_>
        <_>
          19 17 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 12 18 -1.</_>
        <_>
          5 3 4 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 4 12 -1.</_>
        <_>
          1 4 2 6 2.</_>
        <_>
          3 10 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 14 2 -1.</_>
        <_>
          7 19 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 24 5 -1.</_>
        <_>
          8 2 8 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 9 5 3 -1.</_>
        <_>
          17 10 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 6 4 -1.</_>
        <_>
          19 1 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 17 11 2 -1.</_>
        <_>
          2 18 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 5 14 -1.</_>
        <_>
          2 17 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 15 20 -1.</_>
        <_>
          10 15 15 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 18 3 -1.</_>
        <_>
          1 6 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 11 2 -1.</_>
        <_>
          3 6 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 6 16 -1.</_>
        <_>
          9 5 2 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 4 7 -1.</_>
        <_>
          9 12 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 8 2 -1.</_>
        <_>
          14 11 4 1 2.</_>
        <_>
          18 12 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 8 10 -1.</_>
        <_>
          17 5 4 5 2.</_>
        <_>
          21 10 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 24 12 -1.</_>
        <_>
          8 14 8 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 6 7 -1.</_>
        <_>
          3 18 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 14 10 4 -1.</_>
        <_>
          16 14 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 14 6 -1.</_>
        <_>
          1 3 7 3 2.</_>
        <_>
          8 6 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 20 17 -1.</_>
        <_>
          12 4 10 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 20 11 2 -1.</_>
        <_>
          7 21 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 18 11 6 -1.</_>
        <_>
          13 21 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 5 14 -1.</_>
        <_>
          12 17 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 18 21 -1.</_>
        <_>
          13 10 6 7 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 25 16 -1.</_>
        <_>
          0 10 25 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 22 6 3 -1.</_>
        <_>
          22 22 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 13 9 -1.</_>
        <_>
          10 17 13 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 20 18 3 -1.</_>
        <_>
          9 20 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 19 15 -1.</_>
        <_>
          2 14 19 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 13 10 6 -1.</_>
        <_>
          12 15 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 22 12 2 -1.</_>
        <_>
          17 22 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 17 3 -1.</_>
        <_>
          7 10 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 9 10 2 -1.</_>
        <_>
          15 10 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 19 2 6 -1.</_>
        <_>
          2 19 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 8 18 -1.</_>
        <_>
          13 3 4 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 8 12 -1.</_>
        <_>
          0 4 4 6 2.</_>
        <_>
          4 10 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 7 6 -1.</_>
        <_>
          4 8 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 3 9 -1.</_>
        <_>
          1 10 1 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 18 10 -1.</_>
        <_>
          6 3 6 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 10 6 -1.</_>
        <_>
          13 18 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 14 3 -1.</_>
        <_>
          10 12 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 0 2 10 -1.</_>
        <_>
          23 5 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 17 3 -1.</_>
        <_>
          6 12 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 10 1 -1.</_>
        <_>
          14 2 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 18 9 -1.</_>
        <_>
          8 12 6 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 8 12 -1.</_>
        <_>
          9 12 4 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 15 9 2 -1.</_>
        <_>
          2 16 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 8 16 -1.</_>
        <_>
          21 0 4 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 9 3 14 -1.</_>
        <_>
          20 16 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 8 6 -1.</_>
        <_>
          15 8 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 12 18 -1.</_>
        <_>
          6 2 6 9 2.</_>
        <_>
          12 11 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 15 9 -1.</_>
        <_>
          14 8 5 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 20 4 -1.</_>
        <_>
          4 2 10 2 2.</_>
        <_>
          14 4 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 10 2 -1.</_>
        <_>
          8 8 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 13 8 -1.</_>
        <_>
          11 4 13 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 3 8 -1.</_>
        <_>
          4 9 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 21 12 -1.</_>
        <_>
          8 16 7 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 18 16 6 -1.</_>
        <_>
          15 18 8 6 2.</_></rects>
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
          1 19 24 3 -1.</_>
        <_>
          13 19 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 21 11 4 -1.</_>
        <_>
          0 23 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 22 24 -1.</_>
        <_>
          2 8 22 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 10 8 -1.</_>
        <_>
          4 18 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 5 14 -1.</_>
        <_>
          10 17 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 12 4 -1.</_>
        <_>
          9 0 6 4 2.</_></rects>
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
          19 6 6 10 -1.</_>
        <_>
          22 6 3 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 10 9 -1.</_>
        <_>
          10 13 5 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 19 21 5 -1.</_>
        <_>
          10 19 7 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 12 5 2 -1.</_>
        <_>
          16 13 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 12 3 -1.</_>
        <_>
          12 12 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 10 3 14 -1.</_>
        <_>
          19 17 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 21 21 -1.</_>
        <_>
          3 10 21 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 20 4 -1.</_>
        <_>
          1 10 20 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 6 19 -1.</_>
        <_>
          5 2 2 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 13 3 -1.</_>
        <_>
          7 5 13 1 3.</_></rects>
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
          5 10 9 9 -1.</_>
        <_>
          8 10 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 19 15 6 -1.</_>
        <_>
          7 22 15 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 10 19 -1.</_>
        <_>
          14 5 5 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 6 8 8 -1.</_>
        <_>
          17 6 4 4 2.</_>
        <_>
          21 10 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 22 20 1 -1.</_>
        <_>
          10 22 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 4 2 -1.</_>
        <_>
          9 13 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 21 6 -1.</_>
        <_>
          10 1 7 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 15 -1.</_>
        <_>
          1 0 1 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 24 24 1 -1.</_>
        <_>
          13 24 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 1 14 -1.</_>
        <_>
          9 18 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 4 16 -1.</_>
        <_>
          5 1 2 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 15 23 -1.</_>
        <_>
          5 2 5 23 3.</_></rects>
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
          7 10 6 10 -1.</_>
        <_>
          7 10 3 5 2.</_>
        <_>
          10 15 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 13 9 -1.</_>
        <_>
          2 13 13 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 18 9 -1.</_>
        <_>
          12 14 6 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 17 6 6 -1.</_>
        <_>
          0 20 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 22 15 3 -1.</_>
        <_>
          12 23 5 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 24 6 -1.</_>
        <_>
          9 5 8 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 4 8 1 -1.</_>
        <_>
          21 4 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 6 14 -1.</_>
        <_>
          1 9 3 7 2.</_>
        <_>
          4 16 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 21 24 -1.</_>
        <_>
          1 9 21 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 18 12 -1.</_>
        <_>
          14 8 9 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 12 13 -1.</_>
        <_>
          12 4 6 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 10 12 -1.</_>
        <_>
          6 17 10 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 19 8 6 -1.</_>
        <_>
          17 22 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 9 1 16 -1.</_>
        <_>
          15 17 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 12 4 6 -1.</_>
        <_>
          22 12 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 10 6 -1.</_>
        <_>
          15 7 5 3 2.</_>
        <_>
          20 10 5 3 2.</_></rects>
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
          5 16 18 4 -1.</_>
        <_>
          5 18 18 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 21 12 1 -1.</_>
        <_>
          6 21 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 7 3 -1.</_>
        <_>
          5 15 7 1 3.</_></rects>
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
          3 4 15 21 -1.</_>
        <_>
          3 11 15 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 19 12 -1.</_>
        <_>
          0 11 19 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 13 8 -1.</_>
        <_>
          8 4 13 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 16 2 -1.</_>
        <_>
          5 5 16 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 6 14 -1.</_>
        <_>
          5 10 3 7 2.</_>
        <_>
          8 17 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 23 3 2 -1.</_>
        <_>
          9 24 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 7 3 -1.</_>
        <_>
          4 14 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 8 9 -1.</_>
        <_>
          8 12 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 15 9 -1.</_>
        <_>
          9 3 5 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 12 9 -1.</_>
        <_>
          11 12 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 18 3 1 -1.</_>
        <_>
          8 18 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 15 6 -1.</_>
        <_>
          12 6 5 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 18 12 4 -1.</_>
        <_>
          18 18 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 22 15 -1.</_>
        <_>
          3 15 22 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 17 8 7 -1.</_>
        <_>
          4 17 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 4 6 -1.</_>
        <_>
          3 9 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 8 3 -1.</_>
        <_>
          10 10 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 4 3 -1.</_>
        <_>
          12 10 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 20 18 3 -1.</_>
        <_>
          11 20 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 18 6 6 -1.</_>
        <_>
          12 21 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 24 10 1 -1.</_>
        <_>
          20 24 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 16 12 -1.</_>
        <_>
          1 7 8 6 2.</_>
        <_>
          9 13 8 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 20 14 -1.</_>
        <_>
          3 6 10 7 2.</_>
        <_>
          13 13 10 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 12 12 -1.</_>
        <_>
          9 6 6 6 2.</_>
        <_>
          15 12 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 16 12 -1.</_>
        <_>
          7 5 8 6 2.</_>
        <_>
          15 11 8 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 18 12 4 -1.</_>
        <_>
          12 18 6 4 2.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
