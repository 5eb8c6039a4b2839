format: pure-jax calibration 1
constants:
  preferred_speed:
    value: 0.788196
    lo: 0.4
    hi: 1.0
    unit: m/s
    reason: cruising speed of the average ABU on a clear straight; the study's riders took 20-34 s over 8-12 m courses with
      corners
    sd: 0.11794814783389461
    prior_sd: 0.17320508075688773
    identified: false
  reaction_delay:
    value: 0.265629
    lo: 0.1
    hi: 0.45
    unit: s
    reason: mean perception-to-intent delay of the average ABU; human choice reaction times lie in 0.15-0.4 s
    sd: 0.027298389878753205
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
    reason: SD of the torso torque noise; a torque of several Nm moves a ballbot by 0.1 m/s, far beyond the straight lines
      riders held in 0.7 m paths
    fitted: false
  decel:
    value: 0.4
    lo: 0.2
    hi: 0.8
    unit: m/s^2
    reason: deceleration a rider plans to brake with; a seated rider on a ballbot accepts well under 0.1 g
    fitted: false
  lat_accel:
    value: 0.397307
    lo: 0.15
    hi: 0.8
    unit: m/s^2
    reason: lateral acceleration a rider accepts in a turn
    sd: 0.049732887102465116
    prior_sd: 0.18763883748662838
    identified: true
  torso_wn:
    value: 5.0
    lo: 2.5
    hi: 5.0
    unit: rad/s
    reason: bandwidth of the rider's torso control (average ABU)
    sd: 0.6304729634947909
    prior_sd: 0.7216878364870323
    identified: false
  torso_wn_min:
    value: 3.0
    lo: 2.0
    hi: 3.5
    unit: rad/s
    reason: the slowest torso in the population; a torso slower than about 2 rad/s cannot hold a 5 cm margin
    fitted: false
  torso_wn_max:
    value: 3.5
    lo: 3.0
    hi: 6.0
    unit: rad/s
    reason: the fastest torso in the population; voluntary trunk movements stay below about 1 Hz (6 rad/s)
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
    reason: 'logit of the average ABU''s compliance (0: fights the controller''s counter-lean, 1: yields to it)'
    fitted: false
  anticipation:
    value: 0.748884
    lo: 0.2
    hi: 1.2
    unit: s
    reason: how far beyond the reaction delay the rider predicts the robot's cross-track error; 0 s doubles collisions, beyond
      1 s riders overshoot
    sd: 0.042024843210230825
    prior_sd: 0.2886751345948129
    identified: true
  heading_lead:
    value: 0.253978
    lo: 0.1
    hi: 1.0
    unit: m
    reason: how far beyond the lookahead the rider's heading point lies
    sd: 0.05762641901243189
    prior_sd: 0.2598076211353316
    identified: true
  room_time:
    value: 0.150101
    lo: 0.04
    hi: 0.2
    unit: s
    reason: 'a spot with room x beside the robot is passed at x / room_time at most (0.05 m of room: 1.25 to 0.25 m/s)'
    sd: 0.012821760197695242
    prior_sd: 0.046188021535170064
    identified: true
  lateral_gain:
    value: 0.619798
    lo: 0.2
    hi: 1.2
    unit: 1/s
    reason: sideways correction per m of predicted cross-track error
    sd: 0.07087997416383748
    prior_sd: 0.2886751345948129
    identified: true
  yaw_damping:
    value: 0.6
    lo: 0.2
    hi: 1.2
    unit: s
    reason: twist eased off per rad/s of yaw rate already under way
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
- - 0.013911765577446259
  - -0.0026448536143082275
  - -0.00037943184234398596
  - 0.001849233717228131
  - -0.00019182460353705995
  - -0.00029206840870354316
  - -0.001096322536032558
  - -0.0024284510907672005
- - -0.0026448536143082292
  - 0.0024733600595465413
  - 0.0001508465733965322
  - 0.00013819308233630633
  - -0.00013938268704524731
  - 0.004949028026415146
  - -0.0012590025415069998
  - 0.0003234036633616496
- - -0.0003794318423439868
  - 0.00015084657339653308
  - 0.00016439753456720194
  - 6.504090833213179e-05
  - 0.00020028736439469964
  - 0.0016049689508487565
  - 0.00017223068776111384
  - -0.00044722222339291923
- - 0.0018492337172281322
  - 0.00013819308233630715
  - 6.504090833213108e-05
  - 0.0017660874468444837
  - -0.0004159776098382503
  - 0.011540829017926359
  - 0.00046829058095350617
  - -0.0009943323110638345
- - -0.00019182460353706234
  - -0.00013938268704524542
  - 0.00020028736439470018
  - -0.00041597760983824944
  - 0.0007452020899724154
  - 0.00199629151416364
  - 5.071170406678957e-05
  - -0.00022833271579812147
- - -0.0002920684087035315
  - 0.004949028026415167
  - 0.0016049689508487515
  - 0.011540829017926356
  - 0.0019962915141636325
  - 0.39749615769790386
  - 0.012337771539519557
  - -0.020744525176195128
- - -0.0010963225360325567
  - -0.0012590025415069983
  - 0.00017223068776111414
  - 0.000468290580953508
  - 5.071170406678965e-05
  - 0.012337771539519586
  - 0.0033208041681963714
  - -0.0011627182503024687
- - -0.002428451090767196
  - 0.00032340366336164496
  - -0.0004472222233929193
  - -0.0009943323110638371
  - -0.00022833271579812
  - -0.020744525176195162
  - -0.0011627182503024666
  - 0.0050239707374662695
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
  simulated: 34.3421328663826
  low: 32.824963094936976
  high: 35.85930263782822
  paper: 25.9
  paper_se: 2.5
  within_2se: false
- cell: Tc sc
  simulated: 39.43678649862608
  low: 38.575244743551124
  high: 40.29832825370103
  paper: 25.9
  paper_se: 2.6
  within_2se: false
- cell: Tc STW
  simulated: 36.00235855579376
  low: 34.229146092297135
  high: 37.77557101929039
  paper: 26.3
  paper_se: 1.5
  within_2se: false
- cell: Tc STN
  simulated: 48.60542812347412
  low: 48.20675940994534
  high: 49.0040968370029
  paper: 34.3
  paper_se: 3.7
  within_2se: false
- cell: Tc ZZW
  simulated: 29.151312792301177
  low: 27.797693603233583
  high: 30.50493198136877
  paper: 19.6
  paper_se: 2.7
  within_2se: false
- cell: Tc ZZN
  simulated: 34.98098003864288
  low: 33.08904972246685
  high: 36.87291035481892
  paper: 23.3
  paper_se: 2.8
  within_2se: false
- cell: Ct no_sc
  simulated: 1.709375
  low: 1.145534116889435
  high: 2.273215883110565
  paper: 0.7
  paper_se: 0.1
  within_2se: false
- cell: Ct sc
  simulated: 0.275
  low: 0.17755788022811672
  high: 0.37244211977188335
  paper: 0.3
  paper_se: 0.1
  within_2se: true
- cell: Ct STW
  simulated: 0.71875
  low: 0.29230541119568143
  high: 1.1451945888043187
  paper: 0.2
  paper_se: 0.1
  within_2se: false
- cell: Ct STN
  simulated: 1.9375
  low: 1.052437994705942
  high: 2.822562005294058
  paper: 1.1
  paper_se: 0.1
  within_2se: false
- cell: Ct ZZW
  simulated: 0.30625
  low: 0.12431454734671732
  high: 0.4881854526532827
  paper: 0.2
  paper_se: 0.1
  within_2se: true
- cell: Ct ZZN
  simulated: 1.00625
  low: 0.8076788874586398
  high: 1.2048211125413604
  paper: 0.6
  paper_se: 0.1
  within_2se: false
- cell: Cm no_sc
  simulated: 0.171875
  low: 0.12487607975243867
  high: 0.21887392024756133
  paper: 0.6
  paper_se: 0.1
  within_2se: false
- cell: Cm sc
  simulated: 0.0125
  low: -0.015629117040352292
  high: 0.0406291170403523
  paper: 0.2
  paper_se: 0.1
  within_2se: true
- cell: Cm STW
  simulated: 0.025
  low: -0.0074807065906277725
  high: 0.057480706590627775
  paper: 0.1
  paper_se: 0.0
  within_2se: false
- cell: Cm STN
  simulated: 0.00625
  low: -0.013640289408023176
  high: 0.026140289408023175
  paper: 0.6
  paper_se: 0.1
  within_2se: false
- cell: Cm ZZW
  simulated: 0.075
  low: 0.01874176591929541
  high: 0.13125823408070458
  paper: 0.2
  paper_se: 0.1
  within_2se: true
- cell: Cm ZZN
  simulated: 0.2625
  low: 0.1796901216395536
  high: 0.3453098783604464
  paper: 0.6
  paper_se: 0.2
  within_2se: true
- cell: Ci no_sc
  simulated: 2.225
  low: 1.5442598696637841
  high: 2.9057401303362163
  paper: 2.5
  paper_se: 0.4
  within_2se: true
- cell: Ci sc
  simulated: 0.3125
  low: 0.20355639815919632
  high: 0.42144360184080365
  paper: 0.9
  paper_se: 0.2
  within_2se: false
- cell: Ci STW
  simulated: 0.79375
  low: 0.2706442119657003
  high: 1.3168557880342995
  paper: 0.6
  paper_se: 0.2
  within_2se: true
- cell: Ci STN
  simulated: 1.95625
  low: 1.0419455136778102
  high: 2.87055448632219
  paper: 3.0
  paper_se: 0.4
  within_2se: false
- cell: Ci ZZW
  simulated: 0.53125
  low: 0.30301669317684815
  high: 0.7594833068231519
  paper: 0.8
  paper_se: 0.2
  within_2se: true
- cell: Ci ZZN
  simulated: 1.7937500000000002
  low: 1.4936328409337727
  high: 2.0938671590662277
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
      preferred_speed: 0.7881955910488477
      lat_accel: 0.3973070167939659
      room_time: 0.15010071575465908
      anticipation: 0.7488835207186216
      reaction_delay: 0.2656294061103646
      torso_wn: 5.0
      heading_lead: 0.2539779576172845
      lateral_gain: 0.6197984422364744
    cost_on_three_courses: 182.91348811324164
    Ci:
      predicted: 0.79375
      low: -0.009665713303517398
      high: 1.5971657133035173
      paper: 0.6
      paper_se: 0.2
      within_2se: true
    Tc:
      predicted: 36.00235855579376
      low: 32.494786603923004
      high: 39.50993050766452
      paper: 26.3
      paper_se: 1.5
      within_2se: false
  STN:
    theta:
      preferred_speed: 0.7881955910488477
      lat_accel: 0.3973070167939659
      room_time: 0.15010071575465908
      anticipation: 0.7488835207186216
      reaction_delay: 0.2656294061103646
      torso_wn: 5.0
      heading_lead: 0.2539779576172845
      lateral_gain: 0.6197984422364744
    cost_on_three_courses: 127.69834547111081
    Ci:
      predicted: 1.95625
      low: -0.28044982333050483
      high: 4.192949823330505
      paper: 3.0
      paper_se: 0.4
      within_2se: false
    Tc:
      predicted: 48.60542812347412
      low: 46.045934954526885
      high: 51.164921292421354
      paper: 34.3
      paper_se: 3.7
      within_2se: false
  ZZW:
    theta:
      preferred_speed: 0.7854080113052581
      lat_accel: 0.43909985323945355
      room_time: 0.15183824499644752
      anticipation: 0.7342349571684161
      reaction_delay: 0.2186113364159786
      torso_wn: 5.0
      heading_lead: 0.25775949833289985
      lateral_gain: 0.7033119522148439
    cost_on_three_courses: 236.74295034281576
    Ci:
      predicted: 0.6625000000000001
      low: 0.1897962021860155
      high: 1.1352037978139846
      paper: 0.8
      paper_se: 0.2
      within_2se: true
    Tc:
      predicted: 28.36014324426651
      low: 26.54235438900426
      high: 30.17793209952876
      paper: 19.6
      paper_se: 2.7
      within_2se: false
  ZZN:
    theta:
      preferred_speed: 0.8240607081845979
      lat_accel: 0.41666496599578295
      room_time: 0.15240830696647945
      anticipation: 0.7381181646421955
      reaction_delay: 0.25579998491753503
      torso_wn: 5.0
      heading_lead: 0.3167006741022712
      lateral_gain: 0.6350567917676753
    cost_on_three_courses: 190.87356739230918
    Ci:
      predicted: 2.0
      low: 1.2016063146412743
      high: 2.7983936853587257
      paper: 2.5
      paper_se: 0.5
      within_2se: true
    Tc:
      predicted: 34.36237607002258
      low: 30.553703498498926
      high: 38.17104864154623
      paper: 23.3
      paper_se: 2.8
      within_2se: false
provenance:
  command: pure-jax calibrate --calibration FIRST.yaml --iterations 3 --no-progress --out calibration.yaml
  commit: 6fa9d98
  started_from: FIRST.yaml, from pure-jax calibrate (4 iterations from the hand-set values of commit 1b564b8; docs/calibration.md)
  date: 2026-12-24 20:12 UTC
  machine: AMD EPYC (2 cores, shared with other jobs); JAX 0.10.2
  seconds: 1335.9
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
    - 1.0
    - 0.385812
    - 0.137262
    - 0.672084
    - 0.290735
    - 5.0
    - 0.346877
    - 0.524239
    cost: 1549.7272082296531
    trial_costs:
    - 1931.069930413812
    - 744.6837213206286
    - 607.6724109810659
    - 969.7051171931528
    accepted: true
  - iteration: 1
    theta:
    - 0.7401220881452382
    - 0.3859653191314141
    - 0.15497438335648647
    - 0.7179666152576792
    - 0.3013648457060939
    - 5.0
    - 0.2997216099462144
    - 0.585239306619546
    cost: 607.6724109810659
    trial_costs:
    - 4320.649934851143
    - 1243.5543438365044
    - 481.2960353931429
    - 467.79590807091574
    accepted: true
  - iteration: 2
    theta:
    - 0.7443041496076294
    - 0.4134074047766863
    - 0.15846095597567306
    - 0.7343285109894877
    - 0.28275628745059944
    - 5.0
    - 0.2686304842865225
    - 0.6010909525087944
    cost: 467.79590807091574
    trial_costs:
    - 3804.3967377081985
    - 3312.4874667721024
    - 1270.4167082875613
    - 434.140796640265
    accepted: true
  - iteration: 3
    theta:
    - 0.7881955910488477
    - 0.3973070167939659
    - 0.15010071575465908
    - 0.7488835207186216
    - 0.2656294061103646
    - 5.0
    - 0.2539779576172845
    - 0.6197984422364744
    cost: 434.140796640265
  method: Levenberg-Marquardt, forward-difference Jacobian under common random numbers
residuals:
  Tc no_sc: 3.37685314655304
  Tc sc: 5.206456345625415
  Tc STW: 6.468239037195841
  Tc STN: 3.866331925263276
  Tc ZZW: 3.5375232564078423
  Tc ZZN: 4.171778585229601
  Ct no_sc: 10.09375
  Ct sc: -0.24999999999999967
  Ct STW: 5.1875
  Ct STN: 8.374999999999998
  Ct ZZW: 1.0625
  Ct ZZN: 4.062500000000001
  Cm no_sc: -4.281249999999999
  Cm sc: -1.875
  Cm STW: -1.5000000000000002
  Cm STN: -5.9375
  Cm ZZW: -1.25
  Cm ZZN: -1.6874999999999998
  Ci no_sc: -0.6874999999999998
  Ci sc: -2.9375
  Ci STW: 0.9687499999999999
  Ci STN: -2.6093749999999996
  Ci ZZW: -1.3437500000000002
  Ci ZZN: -1.4124999999999996
  halving STW: 0.0
  halving STN: 0.0
  halving ZZW: 0.0
  halving ZZN: 0.0
  groups Tc no_sc: -0.7225950622558599
  groups Tc sc: -0.4050887005451396
  groups Ci no_sc: -2.671875
  groups Ci sc: 0.25000000000000006
  weave sc: 0.0
target: the paper's Table II and text findings
