# The calibration shipped before docs/calibration_runs/2_sixteen.yaml, with room_time set to 0.09 s and heading_lead to 0.45 m as the start of that fit (docs/calibration.md).
format: pure-jax calibration 1
constants:
  preferred_speed:
    value: 0.844134
    lo: 0.4
    hi: 1.0
    unit: m/s
    reason: cruising speed of the average ABU on a clear straight; the study's riders
      took 20-34 s over 8-12 m courses with corners
    sd: 0.09890660508239767
    prior_sd: 0.17320508075688773
    identified: false
  reaction_delay:
    value: 0.254178
    lo: 0.1
    hi: 0.45
    unit: s
    reason: mean perception-to-intent delay of the average ABU; human choice reaction
      times lie in 0.15-0.4 s
    sd: 0.0274753082522294
    prior_sd: 0.10103629710818451
    identified: true
  brake_judgement:
    value: 0.85
    lo: 0.5
    hi: 1.3
    unit: ''
    reason: judged over true braking distance (< 1 brakes late)
    fitted: false
  steering_gain:
    value: 1.0
    lo: 0.5
    hi: 1.6
    unit: ''
    reason: weight of the cross-track correction in the steering
    fitted: false
  preview:
    value: 1.0
    lo: 0.4
    hi: 1.6
    unit: s
    reason: lookahead along the route per m/s of speed
    fitted: false
  jitter:
    value: 0.4
    lo: 0.3
    hi: 1.5
    unit: Nm
    reason: SD of the torso torque noise; a torque of several Nm moves a ballbot by
      0.1 m/s, far beyond the straight lines riders held in 0.7 m paths
    fitted: false
  decel:
    value: 0.4
    lo: 0.2
    hi: 0.8
    unit: m/s^2
    reason: deceleration a rider plans to brake with; a seated rider on a ballbot
      accepts well under 0.1 g
    fitted: false
  lat_accel:
    value: 0.415296
    lo: 0.15
    hi: 0.8
    unit: m/s^2
    reason: lateral acceleration a rider accepts in a turn
    sd: 0.03980499780341263
    prior_sd: 0.18763883748662838
    identified: true
  torso_wn:
    value: 5.0
    lo: 2.5
    hi: 5.0
    unit: rad/s
    reason: bandwidth of the rider's torso control (average ABU)
    sd: 0.37818410971532596
    prior_sd: 0.7216878364870323
    identified: false
  torso_wn_min:
    value: 3.0
    lo: 2.0
    hi: 3.5
    unit: rad/s
    reason: the slowest torso in the population; a torso slower than about 2 rad/s
      cannot hold a 5 cm margin
    fitted: false
  torso_wn_max:
    value: 3.5
    lo: 3.0
    hi: 6.0
    unit: rad/s
    reason: the fastest torso in the population; voluntary trunk movements stay below
      about 1 Hz (6 rad/s)
    fitted: false
  feedback_gain:
    value: 0.3
    lo: 0.1
    hi: 0.8
    unit: ''
    reason: extra lean per unit of (intended - actual) speed / max speed
    fitted: false
  yaw_gain:
    value: 2.5
    lo: 1.0
    hi: 5.0
    unit: 1/rad
    reason: twist command per rad of heading error
    fitted: false
  compliance:
    value: 0.4
    lo: -1.5
    hi: 2.0
    unit: logit
    reason: 'logit of the average ABU''s compliance (0: fights the controller''s counter-lean,
      1: yields to it)'
    fitted: false
  anticipation:
    value: 0.729346
    lo: 0.2
    hi: 1.2
    unit: s
    reason: how far beyond the reaction delay the rider predicts the robot's cross-track
      error; 0 s doubles collisions, beyond 1 s riders overshoot
    sd: 0.06708463526124284
    prior_sd: 0.2886751345948129
    identified: true
  heading_lead:
    value: 0.45
    lo: 0.1
    hi: 1.0
    unit: m
    reason: how far beyond the lookahead the rider's heading point lies
    sd: 0.03437295291985351
    prior_sd: 0.2598076211353316
    identified: true
  room_time:
    value: 0.09
    lo: 0.04
    hi: 0.2
    unit: s
    reason: 'a spot with room x beside the robot is passed at x / room_time at most
      (0.05 m of room: 1.25 to 0.25 m/s)'
    sd: 0.002124517922796292
    prior_sd: 0.046188021535170064
    identified: true
  lateral_gain:
    value: 0.720495
    lo: 0.2
    hi: 1.2
    unit: 1/s
    reason: sideways correction per m of predicted cross-track error
    sd: 0.1157061191954013
    prior_sd: 0.2886751345948129
    identified: true
  yaw_damping:
    value: 0.6
    lo: 0.2
    hi: 1.2
    unit: s
    reason: twist eased off per rad/s of yaw rate already under way
    fitted: false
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
- torso_wn
- heading_lead
- lateral_gain
covariance:
- - 0.009782516528925372
  - 4.9768422526918986e-05
  - 6.17464882127148e-05
  - -0.0033104977372359397
  - -0.00041001067658066973
  - 0.001942012101904988
  - 0.0006476892623554459
  - 0.004409112416315413
- - 4.9768422526923e-05
  - 0.0015844378501296843
  - 4.7409025021877e-05
  - 0.000892211537759016
  - -0.0005215511249676937
  - 0.0016786182321920887
  - -0.0005147124293582546
  - -0.00179754917154338
- - 6.174648821271516e-05
  - 4.740902502187699e-05
  - 4.51357640428267e-06
  - -2.5535391379925576e-06
  - -3.6700820617951634e-05
  - -0.0001642267459157297
  - 1.0987719183713567e-05
  - -1.5614568127889538e-05
- - -0.0033104977372359293
  - 0.0008922115377590185
  - -2.5535391379923666e-06
  - 0.004500348288133987
  - -0.00010125225583243947
  - 0.0020914311360514066
  - -0.0005904957116633372
  - -0.007233102037848847
- - -0.00041001067658067304
  - -0.000521551124967694
  - -3.6700820617951654e-05
  - -0.00010125225583243857
  - 0.000754892563555025
  - 0.002610683438734596
  - -0.0003568032681818454
  - 0.00025219430296736703
- - 0.0019420121019049705
  - 0.0016786182321920872
  - -0.00016422674591572972
  - 0.0020914311360514105
  - 0.002610683438734592
  - 0.14302322084117372
  - -0.0034390765562561047
  - 0.0034352635908969542
- - 0.0006476892623554447
  - -0.0005147124293582547
  - 1.0987719183713547e-05
  - -0.0005904957116633368
  - -0.00035680326818184527
  - -0.0034390765562561077
  - 0.0011814998924304658
  - 0.0010677990954138918
- - 0.004409112416315403
  - -0.0017975491715433835
  - -1.5614568127889785e-05
  - -0.007233102037848845
  - 0.0002521943029673678
  - 0.0034352635908969534
  - 0.0010677990954138924
  - 0.013387906019260412
identified:
- lat_accel
- room_time
- anticipation
- reaction_delay
- heading_lead
- lateral_gain
loose:
- preferred_speed
- torso_wn
cells:
- cell: Tc no_sc
  simulated: 33.894395023584366
  low: 32.47202835554081
  high: 35.316761691627924
  paper: 25.9
  paper_se: 2.5
  within_2se: false
- cell: Tc sc
  simulated: 38.87017514109611
  low: 37.660554406402106
  high: 40.07979587579012
  paper: 25.9
  paper_se: 2.6
  within_2se: false
- cell: Tc STW
  simulated: 35.05991942882538
  low: 33.47194976466256
  high: 36.6478890929882
  paper: 26.3
  paper_se: 1.5
  within_2se: false
- cell: Tc STN
  simulated: 48.54897856712342
  low: 47.523530573943994
  high: 49.57442656030285
  paper: 34.3
  paper_se: 3.7
  within_2se: false
- cell: Tc ZZW
  simulated: 28.48798118829727
  low: 27.280472163765417
  high: 29.69549021282912
  paper: 19.6
  paper_se: 2.7
  within_2se: false
- cell: Tc ZZN
  simulated: 34.442610514163974
  low: 32.65790762891159
  high: 36.22731339941636
  paper: 23.3
  paper_se: 2.8
  within_2se: false
- cell: Ct no_sc
  simulated: 1.721875
  low: 1.32064459019945
  high: 2.12310540980055
  paper: 0.7
  paper_se: 0.1
  within_2se: false
- cell: Ct sc
  simulated: 0.253125
  low: 0.11688498691960347
  high: 0.3893650130803965
  paper: 0.3
  paper_se: 0.1
  within_2se: true
- cell: Ct STW
  simulated: 0.675
  low: 0.27455095493281495
  high: 1.0754490450671852
  paper: 0.2
  paper_se: 0.1
  within_2se: false
- cell: Ct STN
  simulated: 1.78125
  low: 1.1168825735900418
  high: 2.4456174264099584
  paper: 1.1
  paper_se: 0.1
  within_2se: false
- cell: Ct ZZW
  simulated: 0.39375000000000004
  low: 0.2997521595048774
  high: 0.4877478404951227
  paper: 0.2
  paper_se: 0.1
  within_2se: true
- cell: Ct ZZN
  simulated: 1.1
  low: 0.9191550793651645
  high: 1.2808449206348356
  paper: 0.6
  paper_se: 0.1
  within_2se: false
- cell: Cm no_sc
  simulated: 0.1875
  low: 0.09707753968258225
  high: 0.27792246031741774
  paper: 0.6
  paper_se: 0.1
  within_2se: false
- cell: Cm sc
  simulated: 0.021875
  low: -0.007960434112034759
  high: 0.051710434112034756
  paper: 0.2
  paper_se: 0.1
  within_2se: true
- cell: Cm STW
  simulated: 0.0375
  low: -0.031401983663890444
  high: 0.10640198366389045
  paper: 0.1
  paper_se: 0.0
  within_2se: false
- cell: Cm STN
  simulated: 0.0125
  low: -0.027280578816046352
  high: 0.05228057881604635
  paper: 0.6
  paper_se: 0.1
  within_2se: false
- cell: Cm ZZW
  simulated: 0.06875
  low: -0.013259764153383716
  high: 0.1507597641533837
  paper: 0.2
  paper_se: 0.1
  within_2se: true
- cell: Cm ZZN
  simulated: 0.30000000000000004
  low: 0.18288914692419048
  high: 0.41711085307580964
  paper: 0.6
  paper_se: 0.2
  within_2se: true
- cell: Ci no_sc
  simulated: 2.2843750000000003
  low: 1.6582519836638254
  high: 2.910498016336175
  paper: 2.5
  paper_se: 0.4
  within_2se: true
- cell: Ci sc
  simulated: 0.31875
  low: 0.12831497739639847
  high: 0.5091850226036014
  paper: 0.9
  paper_se: 0.2
  within_2se: false
- cell: Ci STW
  simulated: 0.7875
  low: 0.2244490357540907
  high: 1.3505509642459093
  paper: 0.6
  paper_se: 0.2
  within_2se: true
- cell: Ci STN
  simulated: 1.8187499999999999
  low: 1.0651031109665712
  high: 2.5723968890334286
  paper: 3.0
  paper_se: 0.4
  within_2se: false
- cell: Ci ZZW
  simulated: 0.6000000000000001
  low: 0.4250860419572897
  high: 0.7749139580427105
  paper: 0.8
  paper_se: 0.2
  within_2se: true
- cell: Ci ZZN
  simulated: 2.0
  low: 1.5418032476930206
  high: 2.4581967523069794
  paper: 2.5
  paper_se: 0.5
  within_2se: true
findings:
  sc_halves_ci_every_course: 4
  tc_change_within_10pct: 0
  narrow_scores_higher_ci: 4
  no_sc_ci_in_study_range: 4
leave_one_course_out:
  STW:
    theta:
      preferred_speed: 0.8441342126186702
      lat_accel: 0.4152961361296925
      room_time: 0.14986680865277524
      anticipation: 0.729345665394695
      reaction_delay: 0.25417795785740555
      torso_wn: 5.0
      heading_lead: 0.2784808888152973
      lateral_gain: 0.7204950800396949
    cost_on_three_courses: 165.87676477313363
    Ci:
      predicted: 0.7875
      low: 0.013880837972646498
      high: 1.5611191620273535
      paper: 0.6
      paper_se: 0.2
      within_2se: true
    Tc:
      predicted: 35.05991942882538
      low: 31.299405550143234
      high: 38.82043330750753
      paper: 26.3
      paper_se: 1.5
      within_2se: false
  STN:
    theta:
      preferred_speed: 0.8441342126186702
      lat_accel: 0.4152961361296925
      room_time: 0.14986680865277524
      anticipation: 0.729345665394695
      reaction_delay: 0.25417795785740555
      torso_wn: 5.0
      heading_lead: 0.2784808888152973
      lateral_gain: 0.7204950800396949
    cost_on_three_courses: 120.50813425249864
    Ci:
      predicted: 1.8187499999999999
      low: 0.09212166490251672
      high: 3.545378335097483
      paper: 3.0
      paper_se: 0.4
      within_2se: false
    Tc:
      predicted: 48.54897856712342
      low: 46.50163695418107
      high: 50.59632018006577
      paper: 34.3
      paper_se: 3.7
      within_2se: false
  ZZW:
    theta:
      preferred_speed: 0.8441342126186702
      lat_accel: 0.4152961361296925
      room_time: 0.14986680865277524
      anticipation: 0.729345665394695
      reaction_delay: 0.25417795785740555
      torso_wn: 5.0
      heading_lead: 0.2784808888152973
      lateral_gain: 0.7204950800396949
    cost_on_three_courses: 207.67283840117125
    Ci:
      predicted: 0.6000000000000001
      low: 0.11929085711967174
      high: 1.0807091428803284
      paper: 0.8
      paper_se: 0.2
      within_2se: true
    Tc:
      predicted: 28.48798118829727
      low: 26.48536255323562
      high: 30.490599823358917
      paper: 19.6
      paper_se: 2.7
      within_2se: false
  ZZN:
    theta:
      preferred_speed: 0.8441342126186702
      lat_accel: 0.4152961361296925
      room_time: 0.14986680865277524
      anticipation: 0.729345665394695
      reaction_delay: 0.25417795785740555
      torso_wn: 5.0
      heading_lead: 0.2784808888152973
      lateral_gain: 0.7204950800396949
    cost_on_three_courses: 180.89919350861396
    Ci:
      predicted: 2.0
      low: 0.9482539726587829
      high: 3.051746027341217
      paper: 2.5
      paper_se: 0.5
      within_2se: true
    Tc:
      predicted: 34.442610514163974
      low: 31.080762197699567
      high: 37.80445883062838
      paper: 23.3
      paper_se: 2.8
      within_2se: false
provenance:
  command: pure-jax calibrate --iterations 3 --no-progress --out calibration.yaml
  commit: '4484397'
  started_from: the previous shipped fit (two earlier runs from the hand-set values;
    docs/calibration.md)
  date: 2026-12-24 20:34 UTC
  machine: AMD EPYC; 2 cores; JAX 0.10.2
  seconds: 633.7
  trials: 40960
  populations: 4
  riders_per_population: 20
  trials_per_rider_course_mode: 1
  population_seeds: 7000000+p
  iterations: 3
  fd_step: 0.08
  history:
  - iteration: 0
    theta:
    - 0.788196
    - 0.397307
    - 0.150101
    - 0.748884
    - 0.265629
    - 5.0
    - 0.253978
    - 0.619798
    cost: 518.5636065240533
    trial_costs:
    - 1269.2090158267115
    - 870.8818228186972
    - 527.7128173010756
    - 514.801598389796
    accepted: true
  - iteration: 1
    theta:
    - 0.8108240080573542
    - 0.40491856311416685
    - 0.15002697133627427
    - 0.7370552387977617
    - 0.2566806759809982
    - 5.0
    - 0.2625159784653171
    - 0.6435071154550491
    cost: 514.801598389796
    trial_costs:
    - 827.3027836808232
    - 2011.5985567459718
    - 647.2783078014503
    - 489.4522013970316
    accepted: true
  - iteration: 2
    theta:
    - 0.8358783958835193
    - 0.407821754669859
    - 0.1499127182788408
    - 0.7298491888486726
    - 0.2619576607087545
    - 5.0
    - 0.2680522493212571
    - 0.6749613857740719
    cost: 489.4522013970315
    trial_costs:
    - 12102.90162015895
    - 6075.406202872385
    - 565.3672443336468
    - 456.4333018227524
    accepted: true
  - iteration: 3
    theta:
    - 0.8441342126186702
    - 0.4152961361296925
    - 0.14986680865277524
    - 0.729345665394695
    - 0.25417795785740555
    - 5.0
    - 0.2784808888152973
    - 0.7204950800396949
    cost: 456.4333018227524
  method: Levenberg-Marquardt, forward-difference Jacobian under common random numbers
residuals:
  Tc no_sc: 3.197758009433747
  Tc sc: 4.988528900421582
  Tc STW: 5.839946285883587
  Tc STN: 3.8510752884117356
  Tc ZZW: 3.291844884554543
  Tc ZZN: 3.979503755058562
  Ct no_sc: 10.21875
  Ct sc: -0.46875
  Ct STW: 4.75
  Ct STN: 6.812499999999999
  Ct ZZW: 1.9375000000000002
  Ct ZZN: 5.000000000000001
  Cm no_sc: -4.124999999999999
  Cm sc: -1.78125
  Cm STW: -1.25
  Cm STN: -5.875
  Cm ZZW: -1.3125
  Cm ZZN: -1.4999999999999996
  Ci no_sc: -0.5390624999999993
  Ci sc: -2.90625
  Ci STW: 0.9375
  Ci STN: -2.953125
  Ci ZZW: -0.9999999999999998
  Ci ZZN: -1.0
  halving STW: 0.0
  halving STN: 0.0
  halving ZZW: 0.0
  halving ZZN: 0.0
  groups Tc no_sc: -0.6878344130516041
  groups Tc sc: -0.4514090212491845
  groups Ci no_sc: -2.1640625000000004
  groups Ci sc: 0.5
  weave sc: 0.0
  tc change: 4.680244665967645
  unfinished no_sc: 0.0
  unfinished sc: 5.937499999999996
target: the paper's Table II and text findings
