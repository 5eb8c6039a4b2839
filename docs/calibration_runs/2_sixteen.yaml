format: pure-jax calibration 1
constants:
  preferred_speed:
    value: 0.788944
    lo: 0.4
    hi: 1.0
    unit: m/s
    reason: cruising speed of the average ABU on a clear straight; the study's riders took 20-34 s over 8-12 m courses with
      corners
    sd: 0.062804950156565
    prior_sd: 0.17320508075688773
    identified: true
  reaction_delay:
    value: 0.170903
    lo: 0.1
    hi: 0.45
    unit: s
    reason: mean perception-to-intent delay of the average ABU; human choice reaction times lie in 0.15-0.4 s
    sd: 0.0383815544400904
    prior_sd: 0.10103629710818451
    identified: true
  brake_judgement:
    value: 0.726335
    lo: 0.5
    hi: 1.3
    unit: ''
    reason: judged over true braking distance (< 1 brakes late)
    sd: 0.18754665516086635
    prior_sd: 0.23094010767585033
    identified: false
  steering_gain:
    value: 1.00179
    lo: 0.5
    hi: 1.6
    unit: ''
    reason: weight of the cross-track correction in the steering
    sd: 0.1437716017037214
    prior_sd: 0.3175426480542942
    identified: true
  preview:
    value: 0.949902
    lo: 0.4
    hi: 1.6
    unit: s
    reason: lookahead along the route per m/s of speed
    sd: 0.0946326227989548
    prior_sd: 0.3464101615137755
    identified: true
  jitter:
    value: 0.3
    lo: 0.3
    hi: 1.5
    unit: Nm
    reason: SD of the torso torque noise; a torque of several Nm moves a ballbot by 0.1 m/s, far beyond the straight lines
      riders held in 0.7 m paths
    sd: 0.05160995777392503
    prior_sd: 0.34641016151377546
    identified: true
  decel:
    value: 0.70211
    lo: 0.2
    hi: 0.8
    unit: m/s^2
    reason: deceleration a rider plans to brake with; a seated rider on a ballbot accepts well under 0.1 g
    sd: 0.14635669613683192
    prior_sd: 0.17320508075688776
    identified: false
  lat_accel:
    value: 0.494548
    lo: 0.15
    hi: 0.8
    unit: m/s^2
    reason: lateral acceleration a rider accepts in a turn
    sd: 0.04405856475075739
    prior_sd: 0.18763883748662838
    identified: true
  torso_wn:
    value: 5.0
    lo: 2.5
    hi: 5.0
    unit: rad/s
    reason: bandwidth of the rider's torso control (average ABU)
    fitted: false
  torso_wn_min:
    value: 3.0
    lo: 2.0
    hi: 3.5
    unit: rad/s
    reason: the slowest torso in the population; a torso slower than about 2 rad/s cannot hold a 5 cm margin
    fitted: false
  torso_wn_max:
    value: 3.50418
    lo: 3.0
    hi: 6.0
    unit: rad/s
    reason: the fastest torso in the population; voluntary trunk movements stay below about 1 Hz (6 rad/s)
    sd: 0.28647068745915966
    prior_sd: 0.8660254037844387
    identified: true
  feedback_gain:
    value: 0.1
    lo: 0.1
    hi: 0.8
    unit: ''
    reason: extra lean per unit of (intended - actual) speed / max speed
    sd: 0.09857364920166216
    prior_sd: 0.20207259421636906
    identified: true
  yaw_gain:
    value: 2.5
    lo: 1.0
    hi: 5.0
    unit: 1/rad
    reason: twist command per rad of heading error
    fitted: false
  compliance:
    value: 0.349996
    lo: -1.5
    hi: 2.0
    unit: logit
    reason: 'logit of the average ABU''s compliance (0: fights the controller''s counter-lean, 1: yields to it)'
    sd: 0.6173639350387508
    prior_sd: 1.0103629710818451
    identified: false
  anticipation:
    value: 0.737739
    lo: 0.2
    hi: 1.2
    unit: s
    reason: how far beyond the reaction delay the rider predicts the robot's cross-track error; 0 s doubles collisions, beyond
      1 s riders overshoot
    sd: 0.025650549284630814
    prior_sd: 0.2886751345948129
    identified: true
  heading_lead:
    value: 0.485145
    lo: 0.1
    hi: 1.0
    unit: m
    reason: how far beyond the lookahead the rider's heading point lies
    sd: 0.05185015220643296
    prior_sd: 0.2598076211353316
    identified: true
  room_time:
    value: 0.136358
    lo: 0.04
    hi: 0.2
    unit: s
    reason: 'a spot with room x beside the robot is passed at x / room_time at most (0.05 m of room: 1.25 to 0.25 m/s)'
    sd: 0.0052540858874173734
    prior_sd: 0.046188021535170064
    identified: true
  lateral_gain:
    value: 0.711016
    lo: 0.2
    hi: 1.2
    unit: 1/s
    reason: sideways correction per m of predicted cross-track error
    sd: 0.08259710358777093
    prior_sd: 0.2886751345948129
    identified: true
  yaw_damping:
    value: 0.886136
    lo: 0.2
    hi: 1.2
    unit: s
    reason: twist eased off per rad/s of yaw rate already under way
    sd: 0.19171978691506852
    prior_sd: 0.2886751345948129
    identified: false
  sc_room_fraction:
    value: 1.0
    lo: 0.4
    hi: 1.0
    unit: ''
    reason: 'the share of their own room time a rider keeps with the node''s speed assistance on: riders leave part of
      the distance keeping to an assistance they trust (1: none); the study''s riders rode as fast with shared control
      as without it; this file was fitted without it: 1 is the model it was fitted with'
    fitted: false
fitted:
- preferred_speed
- lat_accel
- room_time
- anticipation
- reaction_delay
- heading_lead
- lateral_gain
- jitter
- brake_judgement
- feedback_gain
- compliance
- steering_gain
- torso_wn_max
- decel
- preview
- yaw_damping
covariance:
- - 0.003944461764168613
  - -0.00028571343117618324
  - 0.00011391194434254162
  - 0.0005625430429053031
  - 0.0007678324058838845
  - -0.0006715800960069422
  - 0.002575589074801335
  - 0.0008072418849860925
  - 0.00011579856955612488
  - -0.0027696791534794433
  - -0.011312787434216983
  - -0.0023474540306922666
  - -0.0014927895125038434
  - -0.0029285797374145792
  - -4.040809615365786e-05
  - 0.0006795364129220704
- - -0.00028571343117618037
  - 0.0019411571278966813
  - -7.310363879484689e-05
  - 0.00021755909153728603
  - -0.00015097860908788776
  - 0.0008963422408945702
  - -0.0006104956185881155
  - 0.00018730707437196307
  - 0.0027659078580281188
  - -0.0019629138731496565
  - 0.00022845600079071624
  - 0.0004931681674697105
  - 0.0004416568331524626
  - -0.0014009630371033283
  - -0.0017204333126197566
  - 0.002478146066287822
- - 0.00011391194434254141
  - -7.31036387948472e-05
  - 2.760541851235841e-05
  - 4.877560912169081e-05
  - -1.1737606881631682e-05
  - 2.7891977992779796e-05
  - 8.303608882360533e-05
  - 7.820074648135196e-05
  - 0.00014410984411620165
  - -0.00011412225685542379
  - -0.00020152874192705102
  - -4.840660334140638e-05
  - -0.00022195868516518033
  - 2.6257547658626256e-05
  - -0.00010226670026334135
  - -0.0002585462907679911
- - 0.0005625430429053122
  - 0.0002175590915372757
  - 4.877560912169196e-05
  - 0.0006579506786032743
  - -0.0004884572075397176
  - -3.1234176985068968e-06
  - 0.0007439671545784311
  - 0.00017175492731173454
  - 9.330012255721135e-05
  - -0.0008802462938796689
  - -0.0014202574021850278
  - 0.0013221123506635785
  - -0.00526872696451508
  - -0.0018144028207955013
  - -0.0002888373455152688
  - -0.0012397561435549078
- - 0.0007678324058838667
  - -0.00015097860908787125
  - -1.1737606881633629e-05
  - -0.0004884572075397259
  - 0.0014731437212376231
  - 0.00015885140866699342
  - 0.00014330907223526353
  - -8.992025937934979e-05
  - 0.0013061799506014831
  - 0.0004950035397442368
  - -0.008685660735637427
  - -0.00430854252798466
  - 0.008448779039474073
  - 0.001220331886410517
  - 0.00019667477466525713
  - 0.004236392994613119
- - -0.000671580096006929
  - 0.0008963422408945747
  - 2.7891977992779735e-05
  - -3.1234176985018053e-06
  - 0.0001588514086669846
  - 0.0026884382838302644
  - -0.000982625063314922
  - -0.00046532264103249434
  - 0.0010104584949921136
  - -0.0014810323076419006
  - -0.007749529308536655
  - -0.0013760884469630516
  - 0.0028462919875391407
  - 0.0007438417020738911
  - -0.004145323698648066
  - 0.005127382038203969
- - 0.0025755890748013514
  - -0.000610495618588123
  - 8.30360888236067e-05
  - 0.0007439671545783864
  - 0.00014330907223535688
  - -0.0009826250633148904
  - 0.006822281521088962
  - 0.0008973243799147622
  - 0.0002499289980323562
  - -0.0019040584098908157
  - -0.01145947035226867
  - -0.004671063634342433
  - -0.009529344042919746
  - -0.004502587811658724
  - 0.0011077862863380918
  - -0.0019194884136982224
- - 0.0008072418849860776
  - 0.00018730707437196014
  - 7.820074648135196e-05
  - 0.0001717549273117344
  - -8.992025937936053e-05
  - -0.00046532264103250513
  - 0.0008973243799147462
  - 0.002663587741426325
  - 0.004326281892987247
  - -0.0022999658308196606
  - 0.004699408585751922
  - 0.0007784329928268289
  - -0.0021822983635900674
  - -0.003655738746494582
  - -0.00028507348570372474
  - -0.0001507568328277691
- - 0.00011579856955609256
  - 0.002765907858028129
  - 0.00014410984411620197
  - 9.330012255722113e-05
  - 0.0013061799506014415
  - 0.0010104584949921077
  - 0.0002499289980322996
  - 0.004326281892987262
  - 0.03517374786202892
  - -0.006441040345949701
  - -0.01811263396573624
  - 0.0006226690663868759
  - -0.00027811592637984285
  - 0.0002850358533200597
  - 0.00022073943930245744
  - 0.008994455459481191
- - -0.0027696791534794728
  - -0.0019629138731496396
  - -0.0001141222568554269
  - -0.0008802462938796857
  - 0.0004950035397442534
  - -0.0014810323076418696
  - -0.00190405840989089
  - -0.0022999658308196784
  - -0.006441040345949677
  - 0.00971676431693235
  - 0.007455646788236513
  - -0.002384395427035466
  - 0.009427552123418564
  - 0.004398154784992872
  - 0.004524089551551443
  - -0.0040080596451117926
- - -0.011312787434217078
  - 0.0002284560007907194
  - -0.00020152874192705668
  - -0.0014202574021850124
  - -0.008685660735637512
  - -0.007749529308536653
  - -0.011459470352268741
  - 0.004699408585751757
  - -0.018112633965736508
  - 0.007455646788236635
  - 0.3811382282865308
  - 0.019787966328712277
  - 0.00892956655394078
  - 0.0034342234625992355
  - 0.002769567028084798
  - -0.05859815431099909
- - -0.002347454030692195
  - 0.0004931681674696426
  - -4.840660334139871e-05
  - 0.0013221123506636575
  - -0.004308542527984753
  - -0.0013760884469631348
  - -0.0046710636343420455
  - 0.0007784329928267885
  - 0.0006226690663866997
  - -0.0023843954270354683
  - 0.01978796632871202
  - 0.020670273456453506
  - -0.02655929773746418
  - -0.0031528307864412304
  - 0.0012626193349988169
  - -0.009454935667043028
- - -0.0014927895125040021
  - 0.0004416568331526116
  - -0.00022195868516519958
  - -0.00526872696451511
  - 0.008448779039473983
  - 0.0028462919875392022
  - -0.009529344042920539
  - -0.00218229836359004
  - -0.00027811592637963994
  - 0.009427552123418378
  - 0.008929566553941235
  - -0.026559297737463027
  - 0.08206545477332354
  - 0.018771830403111766
  - -0.0034373472816154266
  - 0.019646965536946132
- - -0.002928579737414594
  - -0.0014009630371032936
  - 2.6257547658622827e-05
  - -0.0018144028207955115
  - 0.0012203318864105223
  - 0.0007438417020739299
  - -0.0045025878116588735
  - -0.003655738746494591
  - 0.00028503585332009134
  - 0.004398154784992827
  - 0.0034342234625990994
  - -0.0031528307864411
  - 0.018771830403111908
  - 0.021420282504088953
  - -0.0003033049940179583
  - -4.490776489939533e-05
- - -4.040809615367476e-05
  - -0.001720433312619762
  - -0.00010226670026334143
  - -0.00028883734551527575
  - 0.00019667477466526928
  - -0.0041453236986480554
  - 0.001107786286338148
  - -0.0002850734857037403
  - 0.00022073943930245757
  - 0.0045240895515514705
  - 0.0027695670280847066
  - 0.0012626193349986967
  - -0.0034373472816153724
  - -0.00030330499401790863
  - 0.008955333297809261
  - -0.0043744158928530645
- - 0.0006795364129220595
  - 0.0024781460662878685
  - -0.0002585462907679935
  - -0.001239756143554875
  - 0.004236392994613033
  - 0.005127382038203962
  - -0.0019194884136984084
  - -0.00015075683282770536
  - 0.008994455459481304
  - -0.004008059645111962
  - -0.05859815431099891
  - -0.009454935667042454
  - 0.019646965536945567
  - -4.4907764899600393e-05
  - -0.00437441589285309
  - 0.03675647669475928
identified:
- preferred_speed
- lat_accel
- room_time
- anticipation
- reaction_delay
- heading_lead
- lateral_gain
- jitter
- feedback_gain
- steering_gain
- torso_wn_max
- preview
loose:
- brake_judgement
- compliance
- decel
- yaw_damping
cells:
- cell: Tc no_sc
  simulated: 30.583197826147078
  low: 28.905384793561865
  high: 32.26101085873229
  paper: 25.9
  paper_se: 2.5
  within_2se: true
- cell: Tc sc
  simulated: 34.09359974861145
  low: 32.38268391697072
  high: 35.804515580252186
  paper: 25.9
  paper_se: 2.6
  within_2se: false
- cell: Tc STW
  simulated: 31.206305027008057
  low: 29.586317226699897
  high: 32.826292827316216
  paper: 26.3
  paper_se: 1.5
  within_2se: false
- cell: Tc STN
  simulated: 43.88166944980621
  low: 42.06310341489847
  high: 45.70023548471395
  paper: 34.3
  paper_se: 3.7
  within_2se: false
- cell: Tc ZZW
  simulated: 25.484888160228728
  low: 24.04777734038273
  high: 26.921998980074726
  paper: 19.6
  paper_se: 2.7
  within_2se: false
- cell: Tc ZZN
  simulated: 28.78073251247406
  low: 26.855933285675995
  high: 30.705531739272125
  paper: 23.3
  paper_se: 2.8
  within_2se: true
- cell: Ct no_sc
  simulated: 1.8562500000000002
  low: 1.3466806087570753
  high: 2.3658193912429253
  paper: 0.7
  paper_se: 0.1
  within_2se: false
- cell: Ct sc
  simulated: 0.675
  low: 0.35386780232085807
  high: 0.996132197679142
  paper: 0.3
  paper_se: 0.1
  within_2se: false
- cell: Ct STW
  simulated: 1.2249999999999999
  low: 0.7377894011405833
  high: 1.7122105988594165
  paper: 0.2
  paper_se: 0.1
  within_2se: false
- cell: Ct STN
  simulated: 2.35
  low: 1.3881103204372152
  high: 3.311889679562785
  paper: 1.1
  paper_se: 0.1
  within_2se: false
- cell: Ct ZZW
  simulated: 0.36875
  low: 0.1868145473467173
  high: 0.5506854526532827
  paper: 0.2
  paper_se: 0.1
  within_2se: true
- cell: Ct ZZN
  simulated: 1.1187500000000001
  low: 0.8293707827741867
  high: 1.4081292172258135
  paper: 0.6
  paper_se: 0.1
  within_2se: false
- cell: Cm no_sc
  simulated: 0.27812499999999996
  low: 0.20663976844019194
  high: 0.34961023155980797
  paper: 0.6
  paper_se: 0.1
  within_2se: false
- cell: Cm sc
  simulated: 0.184375
  low: -0.06583978116870093
  high: 0.43458978116870095
  paper: 0.2
  paper_se: 0.1
  within_2se: true
- cell: Cm STW
  simulated: 0.06875
  low: -0.04079717212062513
  high: 0.17829717212062512
  paper: 0.1
  paper_se: 0.0
  within_2se: false
- cell: Cm STN
  simulated: 0.10625000000000001
  low: -0.07856208086264632
  high: 0.29106208086264634
  paper: 0.6
  paper_se: 0.1
  within_2se: false
- cell: Cm ZZW
  simulated: 0.21875
  low: 0.0999620565003385
  high: 0.3375379434996615
  paper: 0.2
  paper_se: 0.1
  within_2se: true
- cell: Cm ZZN
  simulated: 0.53125
  low: 0.3882795368803841
  high: 0.6742204631196159
  paper: 0.6
  paper_se: 0.2
  within_2se: true
- cell: Ci no_sc
  simulated: 2.690625
  low: 2.005179153300853
  high: 3.3760708466991467
  paper: 2.5
  paper_se: 0.4
  within_2se: true
- cell: Ci sc
  simulated: 1.228125
  low: 0.34599197283505423
  high: 2.110258027164946
  paper: 0.9
  paper_se: 0.2
  within_2se: true
- cell: Ci STW
  simulated: 1.43125
  low: 0.8302472059740645
  high: 2.0322527940259354
  paper: 0.6
  paper_se: 0.2
  within_2se: false
- cell: Ci STN
  simulated: 2.6687499999999997
  low: 1.3779228301968924
  high: 3.959577169803107
  paper: 3.0
  paper_se: 0.4
  within_2se: true
- cell: Ci ZZW
  simulated: 1.025
  low: 0.5880167847463846
  high: 1.4619832152536152
  paper: 0.8
  paper_se: 0.2
  within_2se: true
- cell: Ci ZZN
  simulated: 2.7125
  low: 2.3274974282709056
  high: 3.0975025717290943
  paper: 2.5
  paper_se: 0.5
  within_2se: true
findings:
  sc_halves_ci_every_course: 2
  tc_change_within_10pct: 0
  narrow_scores_higher_ci: 4
  no_sc_ci_in_study_range: 4
leave_one_course_out:
  STW:
    theta:
      preferred_speed: 0.7362125092866759
      lat_accel: 0.544901208008698
      room_time: 0.13780319444851824
      anticipation: 0.7248024502157677
      reaction_delay: 0.15946800664440858
      heading_lead: 0.4638474552090979
      lateral_gain: 0.7460484045827094
      jitter: 0.3
      brake_judgement: 0.8928697815660228
      feedback_gain: 0.1752511458482452
      compliance: 0.14174055895552304
      steering_gain: 1.0391743098479405
      torso_wn_max: 3.639161792239484
      decel: 0.4529089311910425
      preview: 0.9091453332295274
      yaw_damping: 1.0283312857464246
    cost_on_three_courses: 177.13001795808663
    Ci:
      predicted: 1.31875
      low: -0.66072084133236
      high: 3.29822084133236
      paper: 0.6
      paper_se: 0.2
      within_2se: false
    Tc:
      predicted: 31.422009229660034
      low: 28.42367347139677
      high: 34.42034498792329
      paper: 26.3
      paper_se: 1.5
      within_2se: false
  STN:
    theta:
      preferred_speed: 0.7615988119674794
      lat_accel: 0.488290846339753
      room_time: 0.13757957474957686
      anticipation: 0.7654933451564191
      reaction_delay: 0.15573803260146388
      heading_lead: 0.4508254248256013
      lateral_gain: 0.7189409035866231
      jitter: 0.3
      brake_judgement: 0.8046612150659604
      feedback_gain: 0.1
      compliance: -0.5055730456454997
      steering_gain: 1.0292626442397397
      torso_wn_max: 3.6397274680092084
      decel: 0.47299138746893354
      preview: 0.902084817270559
      yaw_damping: 0.9529029329455815
    cost_on_three_courses: 99.02581609022646
    Ci:
      predicted: 3.10625
      low: -2.6037756872754896
      high: 8.816275687275489
      paper: 3.0
      paper_se: 0.4
      within_2se: true
    Tc:
      predicted: 44.522712397575376
      low: 34.55683868215358
      high: 54.48858611299717
      paper: 34.3
      paper_se: 3.7
      within_2se: false
  ZZW:
    theta:
      preferred_speed: 0.7370113544675858
      lat_accel: 0.5017636550579647
      room_time: 0.13898448609058328
      anticipation: 0.7481361837271615
      reaction_delay: 0.13602565655329302
      heading_lead: 0.46160255143431395
      lateral_gain: 0.7477208513192664
      jitter: 0.3
      brake_judgement: 0.9359992398311726
      feedback_gain: 0.10462765753222207
      compliance: -0.43495447508852714
      steering_gain: 1.0449550505105547
      torso_wn_max: 3.6491404964817926
      decel: 0.4542980908007599
      preview: 0.8969101554458724
      yaw_damping: 1.0382500349465134
    cost_on_three_courses: 241.54081482369764
    Ci:
      predicted: 1.29375
      low: 0.031929173473812744
      high: 2.5555708265261874
      paper: 0.8
      paper_se: 0.2
      within_2se: false
    Tc:
      predicted: 26.489622461795808
      low: 24.72595289922251
      high: 28.253292024369106
      paper: 19.6
      paper_se: 2.7
      within_2se: false
  ZZN:
    theta:
      preferred_speed: 0.7330033349647015
      lat_accel: 0.5435861589954011
      room_time: 0.14169332076706825
      anticipation: 0.7521846186370241
      reaction_delay: 0.14234386032299526
      heading_lead: 0.4631609937085174
      lateral_gain: 0.7557920394416439
      jitter: 0.3
      brake_judgement: 0.8637871844853933
      feedback_gain: 0.1
      compliance: 0.08718905967642493
      steering_gain: 1.0378416879738
      torso_wn_max: 3.6348828737518772
      decel: 0.44760357166577125
      preview: 0.9105163848951562
      yaw_damping: 1.0931920102104427
    cost_on_three_courses: 202.11900996700578
    Ci:
      predicted: 2.84375
      low: 1.5617721925834414
      high: 4.125727807416559
      paper: 2.5
      paper_se: 0.5
      within_2se: true
    Tc:
      predicted: 31.19215245246887
      low: 27.590518088016523
      high: 34.79378681692122
      paper: 23.3
      paper_se: 2.8
      within_2se: false
provenance:
  command: pure-jax calibrate --calibration docs/calibration_runs/1_start.yaml --fit preferred_speed lat_accel room_time anticipation
    reaction_delay heading_lead lateral_gain jitter brake_judgement feedback_gain compliance steering_gain torso_wn_max decel
    preview yaw_damping --iterations 3 --no-progress --out docs/calibration_runs/2_sixteen.yaml
  commit: 632e40b
  started_from: docs/calibration_runs/1_start.yaml
  date: 2026-12-25 04:22 UTC
  machine: AMD EPYC; 2 cores; JAX 0.10.2
  seconds: 1323.8
  trials: 61440
  populations: 4
  riders_per_population: 20
  trials_per_rider_course_mode: 1
  population_seeds: 7000000+p
  iterations: 3
  fd_step: 0.08
  history:
  - iteration: 0
    theta:
    - 0.844134
    - 0.415296
    - 0.09
    - 0.729346
    - 0.254178
    - 0.45
    - 0.720495
    - 0.4
    - 0.85
    - 0.3
    - 0.4
    - 1.0
    - 3.5
    - 0.4
    - 1.0
    - 0.6
    cost: 2920.795284704093
    trial_costs:
    - 6673.802401582879
    - 3938.8738764742543
    - 1531.7367678262387
    - 1932.6602606580957
    accepted: true
  - iteration: 1
    theta:
    - 0.9367651761534477
    - 0.5441307069992787
    - 0.10607648316392687
    - 0.6391595745943301
    - 0.2027316007528714
    - 0.399863639253082
    - 0.8108261029285542
    - 0.3
    - 0.7802875211847667
    - 0.12512816059533574
    - 1.5219436488077887
    - 1.2108820394053483
    - 3.6026310976151197
    - 0.3935863411758734
    - 1.0445777671192813
    - 0.9059741878263177
    cost: 1531.7367678262387
    trial_costs:
    - 3935.9753373948506
    - 1738.2291724483118
    - 878.0487342532019
    - 1073.519400600655
    accepted: true
  - iteration: 2
    theta:
    - 0.861504022525531
    - 0.5274535884106734
    - 0.11494545789034578
    - 0.6328896043644169
    - 0.20764765192240658
    - 0.3909429565776534
    - 0.7698068983587261
    - 0.3
    - 0.6678836108592073
    - 0.1
    - 0.463279323181232
    - 1.153384887715618
    - 3.58572889075843
    - 0.3535905695773524
    - 1.0087608141817566
    - 0.9454517371868575
    cost: 878.0487342532018
    trial_costs:
    - 2789.8233792918704
    - 566.059745113541
    - 688.1421217869423
    - 825.2380563756451
    accepted: true
  - iteration: 3
    theta:
    - 0.788943500724354
    - 0.4945482227805237
    - 0.1363575487578858
    - 0.7377387838748803
    - 0.1709034248630012
    - 0.48514488032753456
    - 0.7110160175512287
    - 0.3
    - 0.7263349577452275
    - 0.1
    - 0.3499963472491281
    - 1.0017901819615374
    - 3.5041799913469025
    - 0.7021095951014663
    - 0.9499023210070371
    - 0.8861364164537384
    cost: 566.059745113541
  method: Levenberg-Marquardt, forward-difference Jacobian under common random numbers
residuals:
  Tc no_sc: 1.8732791304588319
  Tc sc: 3.1513845186967133
  Tc STW: 3.2708700180053705
  Tc STN: 2.589640391839517
  Tc ZZW: 2.1795882074921207
  Tc ZZN: 1.9574044687407357
  Ct no_sc: 11.562500000000002
  Ct sc: 3.7500000000000004
  Ct STW: 10.249999999999998
  Ct STN: 12.5
  Ct ZZW: 1.6875
  Ct ZZN: 5.187500000000001
  Cm no_sc: -3.21875
  Cm sc: -0.15625
  Cm STW: -0.625
  Cm STN: -4.937499999999999
  Cm ZZW: 0.1874999999999999
  Cm ZZN: -0.3437499999999999
  Ci no_sc: 0.47656249999999956
  Ci sc: 1.6406249999999993
  Ci STW: 4.156249999999999
  Ci STN: -0.8281250000000007
  Ci ZZW: 1.1249999999999993
  Ci ZZN: 0.4249999999999998
  halving STW: 0.0
  halving STN: 1.0545454545454547
  halving ZZW: 3.1313131313131315
  halving ZZN: 0.0
  groups Tc no_sc: -0.7267724299430846
  groups Tc sc: -0.6581517457962031
  groups Ci no_sc: -2.3984375
  groups Ci sc: 3.046875
  weave sc: 1.0372271831451878
  tc change: 1.4782042820360746
  unfinished no_sc: 0.0
  unfinished sc: 0.0
target: the paper's Table II and text findings
