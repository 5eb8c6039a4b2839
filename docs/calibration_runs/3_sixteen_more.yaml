format: pure-jax calibration 1
constants:
  preferred_speed:
    value: 0.776649
    lo: 0.4
    hi: 1.0
    unit: m/s
    reason: cruising speed of the average ABU on a clear straight; the study's riders took 20-34 s over 8-12 m courses with
      corners
    sd: 0.08606937379830178
    prior_sd: 0.17320508075688773
    identified: true
  reaction_delay:
    value: 0.172093
    lo: 0.1
    hi: 0.45
    unit: s
    reason: mean perception-to-intent delay of the average ABU; human choice reaction times lie in 0.15-0.4 s
    sd: 0.03790689685005012
    prior_sd: 0.10103629710818451
    identified: true
  brake_judgement:
    value: 1.3
    lo: 0.5
    hi: 1.3
    unit: ''
    reason: judged over true braking distance (< 1 brakes late)
    sd: 0.13434492962505507
    prior_sd: 0.23094010767585033
    identified: false
  steering_gain:
    value: 0.951937
    lo: 0.5
    hi: 1.6
    unit: ''
    reason: weight of the cross-track correction in the steering
    sd: 0.17093776610281886
    prior_sd: 0.3175426480542942
    identified: false
  preview:
    value: 0.876508
    lo: 0.4
    hi: 1.6
    unit: s
    reason: lookahead along the route per m/s of speed
    sd: 0.12655141776070578
    prior_sd: 0.3464101615137755
    identified: true
  jitter:
    value: 0.3
    lo: 0.3
    hi: 1.5
    unit: Nm
    reason: SD of the torso torque noise; a torque of several Nm moves a ballbot by 0.1 m/s, far beyond the straight lines
      riders held in 0.7 m paths
    sd: 0.09853332892640178
    prior_sd: 0.34641016151377546
    identified: true
  decel:
    value: 0.434801
    lo: 0.2
    hi: 0.8
    unit: m/s^2
    reason: deceleration a rider plans to brake with; a seated rider on a ballbot accepts well under 0.1 g
    sd: 0.06821671765374408
    prior_sd: 0.17320508075688776
    identified: true
  lat_accel:
    value: 0.694848
    lo: 0.15
    hi: 0.8
    unit: m/s^2
    reason: lateral acceleration a rider accepts in a turn
    sd: 0.10698736152032236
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
    value: 3.533121
    lo: 3.0
    hi: 6.0
    unit: rad/s
    reason: the fastest torso in the population; voluntary trunk movements stay below about 1 Hz (6 rad/s)
    sd: 0.17707307521215135
    prior_sd: 0.8660254037844387
    identified: true
  feedback_gain:
    value: 0.107261
    lo: 0.1
    hi: 0.8
    unit: ''
    reason: extra lean per unit of (intended - actual) speed / max speed
    sd: 0.10099106876104712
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
    value: -0.415999
    lo: -1.5
    hi: 2.0
    unit: logit
    reason: 'logit of the average ABU''s compliance (0: fights the controller''s counter-lean, 1: yields to it)'
    sd: 0.7365772639354895
    prior_sd: 1.0103629710818451
    identified: false
  anticipation:
    value: 0.795119
    lo: 0.2
    hi: 1.2
    unit: s
    reason: how far beyond the reaction delay the rider predicts the robot's cross-track error; 0 s doubles collisions, beyond
      1 s riders overshoot
    sd: 0.028297314674108925
    prior_sd: 0.2886751345948129
    identified: true
  heading_lead:
    value: 0.462062
    lo: 0.1
    hi: 1.0
    unit: m
    reason: how far beyond the lookahead the rider's heading point lies
    sd: 0.0664942724630854
    prior_sd: 0.2598076211353316
    identified: true
  room_time:
    value: 0.145031
    lo: 0.04
    hi: 0.2
    unit: s
    reason: 'a spot with room x beside the robot is passed at x / room_time at most (0.05 m of room: 1.25 to 0.25 m/s)'
    sd: 0.0041904328890741875
    prior_sd: 0.046188021535170064
    identified: true
  lateral_gain:
    value: 0.679696
    lo: 0.2
    hi: 1.2
    unit: 1/s
    reason: sideways correction per m of predicted cross-track error
    sd: 0.11559533698436081
    prior_sd: 0.2886751345948129
    identified: true
  yaw_damping:
    value: 0.97511
    lo: 0.2
    hi: 1.2
    unit: s
    reason: twist eased off per rad/s of yaw rate already under way
    sd: 0.12268334414844943
    prior_sd: 0.2886751345948129
    identified: true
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
- - 0.007407937106031796
  - -0.002739688061759353
  - 2.6484929412746057e-05
  - 0.00042530109819955016
  - 0.0008158245084112943
  - -2.3381346583204998e-05
  - 0.00019893057251392176
  - 0.002330653717142888
  - -0.002262294613811864
  - -0.0012564240242525708
  - -0.03194477770534985
  - 0.0006745756631897591
  - -0.0021421784890672747
  - -0.0009800582504664243
  - -1.3592242253288845e-05
  - -0.0010995690254950803
- - -0.002739688061759353
  - 0.011446295525080153
  - 3.4256472764022875e-05
  - 0.0008746835553793935
  - -0.0010795504799813694
  - -0.002124989483557043
  - -0.0016884580361694714
  - -0.004261069710180874
  - 0.0054837214846073165
  - -0.0003406604962611805
  - 0.025324091306324306
  - 0.0024586043876676346
  - -0.0005984085865750935
  - 0.0003990885592429252
  - 0.003441041859270529
  - -0.0018768023814860284
- - 2.6484929412746057e-05
  - 3.4256472764022875e-05
  - 1.755972779783464e-05
  - 1.677167108899849e-05
  - 8.821073714349246e-06
  - -3.150715877500598e-05
  - -0.00013782621947664174
  - 3.258854922533166e-05
  - -6.678299202752012e-05
  - -5.41215223407607e-05
  - 2.849425757993519e-06
  - -8.07710297240476e-06
  - 0.0002847088859711474
  - -1.1297858557236438e-05
  - 4.776540524362188e-05
  - -0.00010048622178451851
- - 0.00042530109819955016
  - 0.0008746835553793935
  - 1.677167108899849e-05
  - 0.0008007380177655404
  - -0.0003612388116777077
  - 0.00011398302731877393
  - -0.00047561504960968537
  - -0.000934494623712699
  - 6.876858445695887e-05
  - 0.0005066277960402287
  - -0.0017894393363527541
  - 0.0010928682940070994
  - -0.0011594415473395775
  - -0.0004581119043560194
  - -0.0003606249026026761
  - -0.00045467054194452345
- - 0.0008158245084112943
  - -0.0010795504799813694
  - 8.821073714349246e-06
  - -0.0003612388116777077
  - 0.0014369328288003401
  - -0.0011770714010024665
  - 0.001320743207984025
  - 0.0024378161130686094
  - 0.0005347732267116741
  - -0.0011910049003162906
  - -0.007513592888687239
  - -0.001714346317075191
  - 5.21878060621651e-05
  - 0.0001632917017277127
  - 0.001681507690021804
  - 0.0013598579251420954
- - -2.3381346583204998e-05
  - -0.002124989483557043
  - -3.150715877500598e-05
  - 0.00011398302731877393
  - -0.0011770714010024665
  - 0.004421488270395037
  - 0.0006240217432081025
  - -0.0023558990883870423
  - -0.004910295796598447
  - 4.743237677898707e-05
  - -0.007313051925747089
  - -0.002313720060082506
  - 0.0030123028867220887
  - -0.001960862822989005
  - -0.00703753969580566
  - 0.0022331808451990804
- - 0.00019893057251392176
  - -0.0016884580361694714
  - -0.00013782621947664174
  - -0.00047561504960968537
  - 0.001320743207984025
  - 0.0006240217432081025
  - 0.013362281932527934
  - 0.001677762425421094
  - -0.0010876890575297247
  - -0.0011625560387802966
  - 0.02576742313437804
  - -0.016734931561451692
  - -0.0018544193500523592
  - -0.003270255446670618
  - 0.002125334897445953
  - 0.00696236757883241
- - 0.002330653717142888
  - -0.004261069710180874
  - 3.258854922533166e-05
  - -0.000934494623712699
  - 0.0024378161130686094
  - -0.0023558990883870423
  - 0.001677762425421094
  - 0.009708816909318485
  - 0.0010262657808820142
  - -0.004475692173150747
  - -0.024785310987143497
  - -0.0020898412207770254
  - -0.0002877138823825575
  - 0.0016163103266244438
  - 0.0040771797164029025
  - 0.0014709086192390172
- - -0.002262294613811864
  - 0.0054837214846073165
  - -6.678299202752012e-05
  - 6.876858445695887e-05
  - 0.0005347732267116741
  - -0.004910295796598447
  - -0.0010876890575297247
  - 0.0010262657808820142
  - 0.018048560115961
  - 0.003279313586565801
  - 0.02256518853124456
  - 0.0060765282416316325
  - -0.009403644579730613
  - 0.005876487158384963
  - 0.008772310012232758
  - 0.0002290172058287999
- - -0.0012564240242525708
  - -0.0003406604962611805
  - -5.41215223407607e-05
  - 0.0005066277960402287
  - -0.0011910049003162906
  - 4.743237677898707e-05
  - -0.0011625560387802966
  - -0.004475692173150747
  - 0.003279313586565801
  - 0.010199195969498547
  - 0.015861495174862125
  - 0.0041588412152992246
  - -0.00498454369255371
  - -0.00018167613697558672
  - -0.0009581126457740116
  - -0.0038892920129609916
- - -0.03194477770534985
  - 0.025324091306324306
  - 2.849425757993519e-06
  - -0.0017894393363527541
  - -0.007513592888687239
  - -0.007313051925747089
  - 0.02576742313437804
  - -0.024785310987143497
  - 0.02256518853124456
  - 0.015861495174862125
  - 0.5425460657466918
  - -0.0375528608255479
  - 0.005383837652831623
  - -0.0021245197272229503
  - 0.020428935214188673
  - 0.0009874122899804598
- - 0.0006745756631897591
  - 0.0024586043876676346
  - -8.07710297240476e-06
  - 0.0010928682940070994
  - -0.001714346317075191
  - -0.002313720060082506
  - -0.016734931561451692
  - -0.0020898412207770254
  - 0.0060765282416316325
  - 0.0041588412152992246
  - -0.0375528608255479
  - 0.02921971988022201
  - -0.013234499954748537
  - 0.005065173271646529
  - -0.0019776120480696335
  - -0.010604969984279726
- - -0.0021421784890672747
  - -0.0005984085865750935
  - 0.0002847088859711474
  - -0.0011594415473395775
  - 5.21878060621651e-05
  - 0.0030123028867220887
  - -0.0018544193500523592
  - -0.0002877138823825575
  - -0.009403644579730613
  - -0.00498454369255371
  - 0.005383837652831623
  - -0.013234499954748537
  - 0.03135487396508821
  - -0.0015021326008664987
  - -0.0031202201210297816
  - 0.002756027179271707
- - -0.0009800582504664243
  - 0.0003990885592429252
  - -1.1297858557236438e-05
  - -0.0004581119043560194
  - 0.0001632917017277127
  - -0.001960862822989005
  - -0.003270255446670618
  - 0.0016163103266244438
  - 0.005876487158384963
  - -0.00018167613697558672
  - -0.0021245197272229503
  - 0.005065173271646529
  - -0.0015021326008664987
  - 0.00465352056745064
  - 0.0034308151097829603
  - -0.0016894000556169
- - -1.3592242253288845e-05
  - 0.003441041859270529
  - 4.776540524362188e-05
  - -0.0003606249026026761
  - 0.001681507690021804
  - -0.00703753969580566
  - 0.002125334897445953
  - 0.0040771797164029025
  - 0.008772310012232758
  - -0.0009581126457740116
  - 0.020428935214188673
  - -0.0019776120480696335
  - -0.0031202201210297816
  - 0.0034308151097829603
  - 0.01601526133724468
  - -0.0019507507586232781
- - -0.0010995690254950803
  - -0.0018768023814860284
  - -0.00010048622178451851
  - -0.00045467054194452345
  - 0.0013598579251420954
  - 0.0022331808451990804
  - 0.00696236757883241
  - 0.0014709086192390172
  - 0.0002290172058287999
  - -0.0038892920129609916
  - 0.0009874122899804598
  - -0.010604969984279726
  - 0.002756027179271707
  - -0.0016894000556169
  - -0.0019507507586232781
  - 0.015051202931446881
identified:
- preferred_speed
- room_time
- anticipation
- reaction_delay
- heading_lead
- lateral_gain
- jitter
- feedback_gain
- torso_wn_max
- decel
- preview
- yaw_damping
loose:
- lat_accel
- brake_judgement
- compliance
- steering_gain
cells:
- cell: Tc no_sc
  simulated: 31.163000464439392
  low: 29.512975008497953
  high: 32.81302592038083
  paper: 25.9
  paper_se: 2.5
  within_2se: false
- cell: Tc sc
  simulated: 35.16209272146225
  low: 33.465372049537386
  high: 36.858813393387116
  paper: 25.9
  paper_se: 2.6
  within_2se: false
- cell: Tc STW
  simulated: 30.34592870473862
  low: 28.746367289153813
  high: 31.945490120323424
  paper: 26.3
  paper_se: 1.5
  within_2se: false
- cell: Tc STN
  simulated: 45.39508621692657
  low: 43.58480759478978
  high: 47.205364839063364
  paper: 34.3
  paper_se: 3.7
  within_2se: false
- cell: Tc ZZW
  simulated: 25.762809491157533
  low: 24.364986895950977
  high: 27.16063208636409
  paper: 19.6
  paper_se: 2.7
  within_2se: false
- cell: Tc ZZN
  simulated: 31.146361958980563
  low: 29.15885819352418
  high: 33.13386572443695
  paper: 23.3
  paper_se: 2.8
  within_2se: false
- cell: Ct no_sc
  simulated: 1.471875
  low: 0.9432833083380553
  high: 2.000466691661945
  paper: 0.7
  paper_se: 0.1
  within_2se: false
- cell: Ct sc
  simulated: 0.434375
  low: 0.2217720890251865
  high: 0.6469779109748135
  paper: 0.3
  paper_se: 0.1
  within_2se: true
- cell: Ct STW
  simulated: 0.65
  low: 0.4203267211203652
  high: 0.8796732788796349
  paper: 0.2
  paper_se: 0.1
  within_2se: false
- cell: Ct STN
  simulated: 1.6125
  low: 0.7455023851264954
  high: 2.479497614873505
  paper: 1.1
  paper_se: 0.1
  within_2se: false
- cell: Ct ZZW
  simulated: 0.34375
  low: 0.23912884239314008
  high: 0.4483711576068599
  paper: 0.2
  paper_se: 0.1
  within_2se: true
- cell: Ct ZZN
  simulated: 1.20625
  low: 1.0272373953277916
  high: 1.3852626046722085
  paper: 0.6
  paper_se: 0.1
  within_2se: false
- cell: Cm no_sc
  simulated: 0.29062499999999997
  low: 0.23831442119657
  high: 0.34293557880342995
  paper: 0.6
  paper_se: 0.1
  within_2se: false
- cell: Cm sc
  simulated: 0.109375
  low: -0.050882811645408255
  high: 0.26963281164540825
  paper: 0.2
  paper_se: 0.1
  within_2se: true
- cell: Cm STW
  simulated: 0.09375
  low: 0.0055423035267326
  high: 0.1819576964732674
  paper: 0.1
  paper_se: 0.0
  within_2se: false
- cell: Cm STN
  simulated: 0.05625
  low: -0.09739095230932679
  high: 0.20989095230932678
  paper: 0.6
  paper_se: 0.1
  within_2se: false
- cell: Cm ZZW
  simulated: 0.175
  low: 0.03341988235665802
  high: 0.31658011764334193
  paper: 0.2
  paper_se: 0.1
  within_2se: true
- cell: Cm ZZN
  simulated: 0.47500000000000003
  low: 0.41874176591929546
  high: 0.5312582340807046
  paper: 0.6
  paper_se: 0.2
  within_2se: true
- cell: Ci no_sc
  simulated: 2.34375
  low: 1.9668828125561526
  high: 2.7206171874438474
  paper: 2.5
  paper_se: 0.4
  within_2se: true
- cell: Ci sc
  simulated: 0.7625000000000001
  low: 0.17312954605676167
  high: 1.3518704539432385
  paper: 0.9
  paper_se: 0.2
  within_2se: true
- cell: Ci STW
  simulated: 0.9312499999999999
  low: 0.8559465796535962
  high: 1.0065534203464037
  paper: 0.6
  paper_se: 0.2
  within_2se: true
- cell: Ci STN
  simulated: 1.78125
  low: 0.9131123483225597
  high: 2.6493876516774404
  paper: 3.0
  paper_se: 0.4
  within_2se: false
- cell: Ci ZZW
  simulated: 0.86875
  low: 0.42413788609634
  high: 1.31336211390366
  paper: 0.8
  paper_se: 0.2
  within_2se: true
- cell: Ci ZZN
  simulated: 2.6312499999999996
  low: 2.3549252684650908
  high: 2.9075747315349085
  paper: 2.5
  paper_se: 0.5
  within_2se: true
findings:
  sc_halves_ci_every_course: 2
  tc_change_within_10pct: 0
  narrow_scores_higher_ci: 4
  no_sc_ci_in_study_range: 4
leave_one_course_out: {}
provenance:
  command: pure-jax calibrate --calibration docs/calibration_runs/2_sixteen.yaml --fit preferred_speed lat_accel room_time anticipation
    reaction_delay heading_lead lateral_gain jitter brake_judgement feedback_gain compliance steering_gain torso_wn_max decel
    preview yaw_damping --iterations 3 --loco-iterations 0 --no-progress --out docs/calibration_runs/3_sixteen_more.yaml
  commit: eec356c
  started_from: docs/calibration_runs/2_sixteen.yaml
  date: 2026-12-25 04:39 UTC
  machine: AMD EPYC; 2 cores; JAX 0.10.2
  seconds: 827.7
  trials: 51200
  populations: 4
  riders_per_population: 20
  trials_per_rider_course_mode: 1
  population_seeds: 7000000+p
  iterations: 3
  fd_step: 0.08
  history:
  - iteration: 0
    theta:
    - 0.788944
    - 0.494548
    - 0.136358
    - 0.737739
    - 0.170903
    - 0.485145
    - 0.711016
    - 0.3
    - 0.726335
    - 0.1
    - 0.349996
    - 1.00179
    - 3.50418
    - 0.70211
    - 0.949902
    - 0.886136
    cost: 572.6141613918186
    trial_costs:
    - 1133.3675770663367
    - 453.64216766803304
    - 371.4191958023686
    - 513.8624942157564
    accepted: true
  - iteration: 1
    theta:
    - 0.6900986909458895
    - 0.5483708874403195
    - 0.1438646638726885
    - 0.7373656756005935
    - 0.17484328260427986
    - 0.47317417192859246
    - 0.7101631406668517
    - 0.3
    - 0.8134978434016564
    - 0.1140388143427175
    - 0.5801434209886537
    - 1.001387087069804
    - 3.505549650294154
    - 0.49210726001162264
    - 0.9343411010438646
    - 1.033002182869937
    cost: 371.4191958023686
    trial_costs:
    - 590.0430347243689
    - 295.45301800580154
    - 309.7164363361284
    - 339.5147417557583
    accepted: true
  - iteration: 2
    theta:
    - 0.7824757432041157
    - 0.6761842930094958
    - 0.14504897201047584
    - 0.7954890559237395
    - 0.1649633650179213
    - 0.46860719419739905
    - 0.6803784735386714
    - 0.3
    - 1.196792800067357
    - 0.10748007280853318
    - -0.2341874781340032
    - 0.9547638786008369
    - 3.5391468035930123
    - 0.3448738547545851
    - 0.9081291248083767
    - 0.9298963892640646
    cost: 295.45301800580154
    trial_costs:
    - 1093.4404268293194
    - 401.47846685247947
    - 265.43987310714556
    - 269.05019333878136
    accepted: true
  - iteration: 3
    theta:
    - 0.7766491836801213
    - 0.694848054255377
    - 0.1450306990823707
    - 0.7951185996310823
    - 0.1720933819107378
    - 0.4620620824704276
    - 0.6796956553178
    - 0.3
    - 1.3
    - 0.10726092765673892
    - -0.4159993930480238
    - 0.9519369686041665
    - 3.5331210208647525
    - 0.43480118775599486
    - 0.876508208512966
    - 0.9751098592580981
    cost: 265.43987310714556
  leave_one_course_out_iterations: 0
  covariance: 'sandwich: the paper''s SEs and the draw of simulated riders (a bootstrap over riders, 400 draws), with a uniform
    prior over each range'
  method: Levenberg-Marquardt, forward-difference Jacobian under common random numbers
residuals:
  Tc no_sc: 2.1052001857757574
  Tc sc: 3.5623433544085588
  Tc STW: 2.6972858031590783
  Tc STN: 2.998671950520696
  Tc ZZW: 2.2825220337620484
  Tc ZZN: 2.8022721282073437
  Ct no_sc: 7.718750000000001
  Ct sc: 1.3437500000000002
  Ct STW: 4.5
  Ct STN: 5.124999999999999
  Ct ZZW: 1.4374999999999998
  Ct ZZN: 6.0625
  Cm no_sc: -3.09375
  Cm sc: -0.9062500000000001
  Cm STW: -0.1250000000000001
  Cm STN: -5.437499999999999
  Cm ZZW: -0.2500000000000002
  Cm ZZN: -0.6249999999999997
  Ci no_sc: -0.390625
  Ci sc: -0.6874999999999998
  Ci STW: 1.6562499999999996
  Ci STN: -3.046875
  Ci ZZW: 0.3437499999999999
  Ci ZZN: 0.2624999999999993
  halving STW: 0.0
  halving STN: 0.0
  halving ZZW: 1.2359550561797739
  halving ZZN: 0.0
  groups Tc no_sc: -0.7006466531753546
  groups Tc sc: -0.6219865725590646
  groups Ci no_sc: -1.8593749999999998
  groups Ci sc: 2.125
  weave sc: 0.7727840350665364
  tc change: 2.832821607105149
  unfinished no_sc: 0.0
  unfinished sc: 0.0
target: the paper's Table II and text findings
