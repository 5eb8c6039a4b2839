format: pure-jax calibration 1
constants:
  preferred_speed:
    value: 0.73935
    lo: 0.4
    hi: 1.0
    unit: m/s
    reason: cruising speed of the average ABU on a clear straight; the study's riders took 20-34 s over 8-12 m courses with
      corners
    sd: 0.10932478830841816
    prior_sd: 0.17320508075688773
    identified: false
  reaction_delay:
    value: 0.182686
    lo: 0.1
    hi: 0.45
    unit: s
    reason: mean perception-to-intent delay of the average ABU; human choice reaction times lie in 0.15-0.4 s
    sd: 0.03546624610075962
    prior_sd: 0.10103629710818451
    identified: true
  brake_judgement:
    value: 1.285533
    lo: 0.5
    hi: 1.3
    unit: ''
    reason: judged over true braking distance (< 1 brakes late)
    sd: 0.1843226159069263
    prior_sd: 0.23094010767585033
    identified: false
  steering_gain:
    value: 0.951896
    lo: 0.5
    hi: 1.6
    unit: ''
    reason: weight of the cross-track correction in the steering
    sd: 0.14958706444306497
    prior_sd: 0.3175426480542942
    identified: true
  preview:
    value: 0.904192
    lo: 0.4
    hi: 1.6
    unit: s
    reason: lookahead along the route per m/s of speed
    sd: 0.1302611540852239
    prior_sd: 0.3464101615137755
    identified: true
  jitter:
    value: 0.3
    lo: 0.3
    hi: 1.5
    unit: Nm
    reason: SD of the torso torque noise; a torque of several Nm moves a ballbot by 0.1 m/s, far beyond the straight lines
      riders held in 0.7 m paths
    sd: 0.090618194432461
    prior_sd: 0.34641016151377546
    identified: true
  decel:
    value: 0.443186
    lo: 0.2
    hi: 0.8
    unit: m/s^2
    reason: deceleration a rider plans to brake with; a seated rider on a ballbot accepts well under 0.1 g
    sd: 0.08551067114672463
    prior_sd: 0.17320508075688776
    identified: true
  lat_accel:
    value: 0.661065
    lo: 0.15
    hi: 0.8
    unit: m/s^2
    reason: lateral acceleration a rider accepts in a turn
    sd: 0.10142841767010198
    prior_sd: 0.18763883748662838
    identified: false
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
    value: 3.527047
    lo: 3.0
    hi: 6.0
    unit: rad/s
    reason: the fastest torso in the population; voluntary trunk movements stay below about 1 Hz (6 rad/s)
    sd: 0.22652574235527373
    prior_sd: 0.8660254037844387
    identified: true
  feedback_gain:
    value: 0.1
    lo: 0.1
    hi: 0.8
    unit: ''
    reason: extra lean per unit of (intended - actual) speed / max speed
    sd: 0.10554836272089743
    prior_sd: 0.20207259421636906
    identified: false
  yaw_gain:
    value: 2.5
    lo: 1.0
    hi: 5.0
    unit: 1/rad
    reason: twist command per rad of heading error
    fitted: false
  compliance:
    value: -0.906929
    lo: -1.5
    hi: 2.0
    unit: logit
    reason: 'logit of the average ABU''s compliance (0: fights the controller''s counter-lean, 1: yields to it)'
    sd: 0.781367050142319
    prior_sd: 1.0103629710818451
    identified: false
  anticipation:
    value: 0.796815
    lo: 0.2
    hi: 1.2
    unit: s
    reason: how far beyond the reaction delay the rider predicts the robot's cross-track error; 0 s doubles collisions, beyond
      1 s riders overshoot
    sd: 0.03268515934469968
    prior_sd: 0.2886751345948129
    identified: true
  heading_lead:
    value: 0.462005
    lo: 0.1
    hi: 1.0
    unit: m
    reason: how far beyond the lookahead the rider's heading point lies
    sd: 0.070160926862437
    prior_sd: 0.2598076211353316
    identified: true
  room_time:
    value: 0.145676
    lo: 0.04
    hi: 0.2
    unit: s
    reason: 'a spot with room x beside the robot is passed at x / room_time at most (0.05 m of room: 1.25 to 0.25 m/s)'
    sd: 0.0039494549837167945
    prior_sd: 0.046188021535170064
    identified: true
  lateral_gain:
    value: 0.681427
    lo: 0.2
    hi: 1.2
    unit: 1/s
    reason: sideways correction per m of predicted cross-track error
    sd: 0.041348088075601745
    prior_sd: 0.2886751345948129
    identified: true
  yaw_damping:
    value: 0.945561
    lo: 0.2
    hi: 1.2
    unit: s
    reason: twist eased off per rad/s of yaw rate already under way
    sd: 0.2130598508833268
    prior_sd: 0.2886751345948129
    identified: false
  sc_room_fraction:
    value: 1.0
    lo: 0.4
    hi: 1.0
    unit: ''
    reason: 'the share of their own room time a rider keeps with the node''s speed assistance on: riders leave part of
      the distance keeping to an assistance they trust (1: none); the study''s riders rode as fast with shared control
      as without it; not yet fitted: 1 is the model the other constants were fitted with'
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
- - 0.011951909338680445
  - -0.005013211214259832
  - -1.6212272479076486e-05
  - 0.0009820638675953823
  - 0.0009928969044978126
  - -0.001937841120870799
  - -0.0011734219072434948
  - 0.0021650019209445933
  - -0.0023783738927873055
  - -0.0052830112368869465
  - -0.020005021970962267
  - 0.004497340290248878
  - -0.005503934359856715
  - -0.0015098371867268026
  - 0.0020989367484142707
  - -0.008509354929367805
- - -0.005013211214259832
  - 0.010287723911060654
  - 5.518681367891648e-05
  - -3.5762584009524064e-05
  - -0.0003814937535963094
  - 0.003261445276594516
  - 0.0008425678369793543
  - -0.00047813136975490326
  - -0.0005706344675800907
  - -0.0025559821742679833
  - -0.0017181263278429047
  - -0.0020890677905696362
  - 0.0029168557515269655
  - -0.004032194094878662
  - -0.005539288960298992
  - 0.009515102209145167
- - -1.6212272479076486e-05
  - 5.518681367891648e-05
  - 1.5598194668405424e-05
  - 2.0915001511897133e-05
  - 2.779767906733357e-06
  - -2.5519310729414608e-05
  - 6.906260686623509e-06
  - -2.9878046901878138e-05
  - -1.822082106278729e-05
  - -4.102507117240241e-05
  - 0.00013325900235037705
  - -0.0001247734828589361
  - 0.0001124065010168055
  - -5.12362865113838e-05
  - 2.2342256732226628e-05
  - -7.81793636044721e-05
- - 0.0009820638675953823
  - -3.5762584009524064e-05
  - 2.0915001511897133e-05
  - 0.0010683196413884088
  - -5.678174036896376e-05
  - 4.13673934807627e-05
  - 0.00014517810490090346
  - 0.00021463602707802356
  - -0.001366141174499388
  - -0.0014103207413014684
  - 0.005275916523003773
  - 0.0012585027694658971
  - -0.003905585616107524
  - -0.00025539476214710144
  - 0.00021055850172220503
  - 0.0013268748544808591
- - 0.0009928969044978126
  - -0.0003814937535963094
  - 2.779767906733357e-06
  - -5.678174036896376e-05
  - 0.001257854612479647
  - -0.001142453732106473
  - -0.0004678204301136462
  - 4.608940440115097e-05
  - 0.0021809193639287026
  - -0.0005271005232241305
  - -0.013420900193086737
  - -0.0007365837591818521
  - 0.001960089372090402
  - -6.18050086944695e-05
  - 0.0023152933655051114
  - 0.0016121804238844984
- - -0.001937841120870799
  - 0.003261445276594516
  - -2.5519310729414608e-05
  - 4.13673934807627e-05
  - -0.001142453732106473
  - 0.004922555658196232
  - 0.0002268611921892564
  - 0.0002668825990404954
  - -0.0030987368334862934
  - -0.0017299520006308468
  - 0.020753787347719224
  - 0.005331315168501367
  - -0.00769083095079164
  - -0.0018774093691493476
  - -0.007857443755997139
  - 0.006997149384897085
- - -0.0011734219072434948
  - 0.0008425678369793543
  - 6.906260686623509e-06
  - 0.00014517810490090346
  - -0.0004678204301136462
  - 0.0002268611921892564
  - 0.0017096643875077193
  - -0.0002690856860352422
  - -0.0007319829562417063
  - 0.0017059282170240947
  - 0.0061482346132609444
  - -0.002786739728202527
  - 0.0009707181635030997
  - -0.0009860441816424465
  - -0.0015134328920397883
  - -0.0014107444535337806
- - 0.0021650019209445933
  - -0.00047813136975490326
  - -2.9878046901878138e-05
  - 0.00021463602707802356
  - 4.608940440115097e-05
  - 0.0002668825990404954
  - -0.0002690856860352422
  - 0.008211657162199305
  - -0.0015502240114209983
  - -0.0023710702850978996
  - -0.024512808177903706
  - 0.004146934048121139
  - -0.0055641059090850865
  - -0.001011926474241481
  - -0.0014907811010394592
  - 0.004489039355100828
- - -0.0023783738927873055
  - -0.0005706344675800907
  - -1.822082106278729e-05
  - -0.001366141174499388
  - 0.0021809193639287026
  - -0.0030987368334862934
  - -0.0007319829562417063
  - -0.0015502240114209983
  - 0.033974826734772284
  - 0.003797016575661532
  - -0.014737561208567831
  - -0.010406270938879199
  - 0.019056832449743426
  - 0.00595800111294589
  - 0.007410358627498993
  - 0.0006313891193002066
- - -0.0052830112368869465
  - -0.0025559821742679833
  - -4.102507117240241e-05
  - -0.0014103207413014684
  - -0.0005271005232241305
  - -0.0017299520006308468
  - 0.0017059282170240947
  - -0.0023710702850978996
  - 0.003797016575661532
  - 0.01114045687306213
  - 0.005742960476755855
  - -0.008258304839717978
  - 0.009542241983446522
  - 0.0010021351665661796
  - 0.0020973876904845533
  - -0.008388747557737913
- - -0.020005021970962267
  - -0.0017181263278429047
  - 0.00013325900235037705
  - 0.005275916523003773
  - -0.013420900193086737
  - 0.020753787347719224
  - 0.0061482346132609444
  - -0.024512808177903706
  - -0.014737561208567831
  - 0.005742960476755855
  - 0.6105344670481093
  - 0.02186755402596919
  - -0.05601397720449998
  - 0.008440033798523604
  - -0.03476718259885128
  - -0.00376905033715641
- - 0.004497340290248878
  - -0.0020890677905696362
  - -0.0001247734828589361
  - 0.0012585027694658971
  - -0.0007365837591818521
  - 0.005331315168501367
  - -0.002786739728202527
  - 0.004146934048121139
  - -0.010406270938879199
  - -0.008258304839717978
  - 0.02186755402596919
  - 0.022376289848693668
  - -0.0302551940549458
  - 0.00022257291295153992
  - -0.008046485576892347
  - 0.011622202403399288
- - -0.005503934359856715
  - 0.0029168557515269655
  - 0.0001124065010168055
  - -0.003905585616107524
  - 0.001960089372090402
  - -0.00769083095079164
  - 0.0009707181635030997
  - -0.0055641059090850865
  - 0.019056832449743426
  - 0.009542241983446522
  - -0.05601397720449998
  - -0.0302551940549458
  - 0.051313911949607854
  - 0.0012516181352438312
  - 0.012873391934700558
  - -0.015761088540544185
- - -0.0015098371867268026
  - -0.004032194094878662
  - -5.12362865113838e-05
  - -0.00025539476214710144
  - -6.18050086944695e-05
  - -0.0018774093691493476
  - -0.0009860441816424465
  - -0.001011926474241481
  - 0.00595800111294589
  - 0.0010021351665661796
  - 0.008440033798523604
  - 0.00022257291295153992
  - 0.0012516181352438312
  - 0.0073120748799632845
  - 0.004578925848518278
  - -0.00032662508778146925
- - 0.0020989367484142707
  - -0.005539288960298992
  - 2.2342256732226628e-05
  - 0.00021055850172220503
  - 0.0023152933655051114
  - -0.007857443755997139
  - -0.0015134328920397883
  - -0.0014907811010394592
  - 0.007410358627498993
  - 0.0020973876904845533
  - -0.03476718259885128
  - -0.008046485576892347
  - 0.012873391934700558
  - 0.004578925848518278
  - 0.016967968263614443
  - -0.006725274759133224
- - -0.008509354929367805
  - 0.009515102209145167
  - -7.81793636044721e-05
  - 0.0013268748544808591
  - 0.0016121804238844984
  - 0.006997149384897085
  - -0.0014107444535337806
  - 0.004489039355100828
  - 0.0006313891193002066
  - -0.008388747557737913
  - -0.00376905033715641
  - 0.011622202403399288
  - -0.015761088540544185
  - -0.00032662508778146925
  - -0.006725274759133224
  - 0.04539450005842545
identified:
- room_time
- anticipation
- reaction_delay
- heading_lead
- lateral_gain
- jitter
- steering_gain
- torso_wn_max
- decel
- preview
loose:
- preferred_speed
- lat_accel
- brake_judgement
- feedback_gain
- compliance
- yaw_damping
cells:
- cell: Tc no_sc
  simulated: 31.58678331971169
  low: 29.869106186774054
  high: 33.30446045264932
  paper: 25.9
  paper_se: 2.5
  within_2se: false
- cell: Tc sc
  simulated: 35.37280224561691
  low: 33.63380512977711
  high: 37.11179936145671
  paper: 25.9
  paper_se: 2.6
  within_2se: false
- cell: Tc STW
  simulated: 30.793045079708097
  low: 29.099076254648544
  high: 32.48701390476765
  paper: 26.3
  paper_se: 1.5
  within_2se: false
- cell: Tc STN
  simulated: 45.60553741455078
  low: 43.78228082857414
  high: 47.428794000527425
  paper: 34.3
  paper_se: 3.7
  within_2se: false
- cell: Tc ZZW
  simulated: 26.116888856887815
  low: 24.621338555714395
  high: 27.612439158061235
  paper: 19.6
  paper_se: 2.7
  within_2se: false
- cell: Tc ZZN
  simulated: 31.403699779510497
  low: 29.407875888895102
  high: 33.399523670125895
  paper: 23.3
  paper_se: 2.8
  within_2se: false
- cell: Ct no_sc
  simulated: 1.39375
  low: 0.9518154005924954
  high: 1.8356845994075046
  paper: 0.7
  paper_se: 0.1
  within_2se: false
- cell: Ct sc
  simulated: 0.446875
  low: 0.2399299443002927
  high: 0.6538200556997074
  paper: 0.3
  paper_se: 0.1
  within_2se: true
- cell: Ct STW
  simulated: 0.5687500000000001
  low: 0.2982128152065599
  high: 0.8392871847934402
  paper: 0.2
  paper_se: 0.1
  within_2se: false
- cell: Ct STN
  simulated: 1.6875
  low: 0.9116937165068913
  high: 2.4633062834931088
  paper: 1.1
  paper_se: 0.1
  within_2se: false
- cell: Ct ZZW
  simulated: 0.2875
  low: 0.1516234558101992
  high: 0.42337654418980075
  paper: 0.2
  paper_se: 0.1
  within_2se: true
- cell: Ct ZZN
  simulated: 1.1375
  low: 0.9610846070534652
  high: 1.3139153929465348
  paper: 0.6
  paper_se: 0.1
  within_2se: false
- cell: Cm no_sc
  simulated: 0.25937499999999997
  low: 0.1936567292856124
  high: 0.32509327071438754
  paper: 0.6
  paper_se: 0.1
  within_2se: false
- cell: Cm sc
  simulated: 0.075
  low: -0.04097932071273415
  high: 0.19097932071273416
  paper: 0.2
  paper_se: 0.1
  within_2se: true
- cell: Cm STW
  simulated: 0.07500000000000001
  low: -0.010935872046457698
  high: 0.1609358720464577
  paper: 0.1
  paper_se: 0.0
  within_2se: false
- cell: Cm STN
  simulated: 0.05
  low: -0.0474421197718833
  high: 0.14744211977188332
  paper: 0.6
  paper_se: 0.1
  within_2se: false
- cell: Cm ZZW
  simulated: 0.10625000000000001
  low: 0.024240235846616304
  high: 0.18825976415338372
  paper: 0.2
  paper_se: 0.1
  within_2se: true
- cell: Cm ZZN
  simulated: 0.4375
  low: 0.39771942118395365
  high: 0.47728057881604635
  paper: 0.6
  paper_se: 0.2
  within_2se: true
- cell: Ci no_sc
  simulated: 2.171875
  low: 1.9243094706153179
  high: 2.419440529384682
  paper: 2.5
  paper_se: 0.4
  within_2se: true
- cell: Ci sc
  simulated: 0.671875
  low: 0.18456290950343224
  high: 1.1591870904965678
  paper: 0.9
  paper_se: 0.2
  within_2se: true
- cell: Ci STW
  simulated: 0.79375
  low: 0.7738597105919768
  high: 0.8136402894080231
  paper: 0.6
  paper_se: 0.2
  within_2se: true
- cell: Ci STN
  simulated: 1.8375
  low: 0.9877088681453511
  high: 2.6872911318546486
  paper: 3.0
  paper_se: 0.4
  within_2se: false
- cell: Ci ZZW
  simulated: 0.6062500000000001
  low: 0.28573437670918356
  high: 0.9267656232908166
  paper: 0.8
  paper_se: 0.2
  within_2se: true
- cell: Ci ZZN
  simulated: 2.45
  low: 2.347286987161974
  high: 2.5527130128380264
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
      preferred_speed: 0.7627348255072921
      lat_accel: 0.49015094577553214
      room_time: 0.12413810889454764
      anticipation: 0.6268381778290212
      reaction_delay: 0.18695416043477922
      heading_lead: 0.36977780883341166
      lateral_gain: 0.7208116853998126
      jitter: 0.3
      brake_judgement: 0.7729177782013491
      feedback_gain: 0.5194594109297646
      compliance: 1.2884245980952354
      steering_gain: 0.740455011453636
      torso_wn_max: 4.557198318709832
      decel: 0.7172157262125374
      preview: 0.7783151442800658
      yaw_damping: 0.9510552850808881
    cost_on_three_courses: 358.0926694227875
    start: centre of each declared range
    iterations: 5
    Ci:
      predicted: 4.20625
      low: -0.03299236891970114
      high: 8.445492368919702
      paper: 0.6
      paper_se: 0.2
      within_2se: false
    Tc:
      predicted: 31.46154388189316
      low: 28.19022191735188
      high: 34.732865846434436
      paper: 26.3
      paper_se: 1.5
      within_2se: false
  STN:
    theta:
      preferred_speed: 0.6386127066147597
      lat_accel: 0.4557994928609164
      room_time: 0.15491342836417923
      anticipation: 0.6965154888613072
      reaction_delay: 0.16408174910614787
      heading_lead: 0.5986707973665976
      lateral_gain: 0.6165029871367148
      jitter: 0.3
      brake_judgement: 1.17447854295356
      feedback_gain: 0.1223662239104715
      compliance: -0.6217893869749775
      steering_gain: 0.9878306450408877
      torso_wn_max: 4.1843947784587145
      decel: 0.5278482755832666
      preview: 0.7655844503466731
      yaw_damping: 1.0315043731418532
    cost_on_three_courses: 111.42129776512192
    start: centre of each declared range
    iterations: 5
    Ci:
      predicted: 3.075
      low: -1.1550671173791134
      high: 7.305067117379114
      paper: 3.0
      paper_se: 0.4
      within_2se: true
    Tc:
      predicted: 46.77113010883332
      low: 36.72116861669015
      high: 56.82109160097649
      paper: 34.3
      paper_se: 3.7
      within_2se: false
  ZZW:
    theta:
      preferred_speed: 0.576580187520705
      lat_accel: 0.4520720002533275
      room_time: 0.12604914029347541
      anticipation: 0.6245117982684716
      reaction_delay: 0.17104632628734254
      heading_lead: 0.5289760059093146
      lateral_gain: 0.640133211763564
      jitter: 0.4495228684641291
      brake_judgement: 0.5
      feedback_gain: 0.41397067221811135
      compliance: 0.4372192602236244
      steering_gain: 0.8799353584585222
      torso_wn_max: 4.313502980205685
      decel: 0.25587290608374536
      preview: 0.690926789288111
      yaw_damping: 1.0698944489033138
    cost_on_three_courses: 552.5722551571511
    start: centre of each declared range
    iterations: 5
    Ci:
      predicted: 1.09375
      low: -0.3184973668823954
      high: 2.5059973668823954
      paper: 0.8
      paper_se: 0.2
      within_2se: true
    Tc:
      predicted: 27.90093296766281
      low: 26.010473290589424
      high: 29.7913926447362
      paper: 19.6
      paper_se: 2.7
      within_2se: false
  ZZN:
    theta:
      preferred_speed: 0.544024798611967
      lat_accel: 0.7868806651301661
      room_time: 0.12778520488222145
      anticipation: 0.6530945450534444
      reaction_delay: 0.23870077346310128
      heading_lead: 0.3485842757786517
      lateral_gain: 0.5280893755705138
      jitter: 0.3
      brake_judgement: 0.6406974659328187
      feedback_gain: 0.21115704250606743
      compliance: 1.539282964485135
      steering_gain: 1.2323582343743056
      torso_wn_max: 4.336295665326824
      decel: 0.5794399254417195
      preview: 0.8928064219470031
      yaw_damping: 0.994237649212286
    cost_on_three_courses: 243.1017540759529
    start: centre of each declared range
    iterations: 5
    Ci:
      predicted: 2.8062500000000004
      low: -0.6818597011811942
      high: 6.294359701181195
      paper: 2.5
      paper_se: 0.5
      within_2se: true
    Tc:
      predicted: 33.03756796121597
      low: 28.40683456201251
      high: 37.668301360419434
      paper: 23.3
      paper_se: 2.8
      within_2se: false
provenance:
  command: pure-jax calibrate --iterations 0 --loco-iterations 3 --no-progress --out pure_jax/rider/calibration.yaml
  commit: 5719d04
  started_from: shipped (pure_jax/rider/calibration.yaml)
  date: 2026-12-25 08:21 UTC
  machine: AMD EPYC; 2 cores; JAX 0.10.2
  seconds: 4711.8
  trials: 215680
  populations: 4
  riders_per_population: 20
  trials_per_rider_course_mode: 1
  population_seeds: 7000000+p
  iterations: 0
  fd_step: 0.08
  history:
  - iteration: 0
    theta:
    - 0.73935
    - 0.661065
    - 0.145676
    - 0.796815
    - 0.182686
    - 0.462005
    - 0.681427
    - 0.3
    - 1.285533
    - 0.1
    - -0.906929
    - 0.951896
    - 3.527047
    - 0.443186
    - 0.904192
    - 0.945561
    cost: 247.40149226074578
  leave_one_course_out_iterations: 3
  covariance: 'sandwich: the paper''s SEs and the draw of simulated riders (a bootstrap over riders, 400 draws), with a uniform
    prior over each range'
  method: Levenberg-Marquardt, forward-difference Jacobian under common random numbers
residuals:
  Tc no_sc: 2.274713327884676
  Tc sc: 3.6433854790834275
  Tc STW: 2.9953633864720643
  Tc STN: 3.0555506525812928
  Tc ZZW: 2.413662539588079
  Tc ZZN: 2.89417849268232
  Ct no_sc: 6.937500000000001
  Ct sc: 1.4687500000000002
  Ct STW: 3.6875000000000004
  Ct STN: 5.874999999999999
  Ct ZZW: 0.8749999999999997
  Ct ZZN: 5.374999999999999
  Cm no_sc: -3.40625
  Cm sc: -1.25
  Cm STW: -0.4999999999999999
  Cm STN: -5.499999999999999
  Cm ZZW: -0.9375
  Cm ZZN: -0.8124999999999999
  Ci no_sc: -0.8203125
  Ci sc: -1.140625
  Ci STW: 0.9687499999999999
  Ci STN: -2.90625
  Ci ZZW: -0.9687499999999999
  Ci ZZN: -0.09999999999999964
  halving STW: 0.0
  halving STN: 0.0
  halving ZZW: 0.0
  halving ZZN: 0.0
  groups Tc no_sc: -0.7206599020957952
  groups Tc sc: -0.6473585321353029
  groups Ci no_sc: -1.6171874999999996
  groups Ci sc: 1.7343750000000002
  weave sc: 0.6074767998472406
  tc change: 1.9860857232099376
  unfinished no_sc: 0.0
  unfinished sc: 0.0
target: the paper's Table II and text findings
