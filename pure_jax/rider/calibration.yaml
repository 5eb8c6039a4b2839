format: pure-jax calibration 1
constants:
  preferred_speed:
    value: 0.73935
    lo: 0.4
    hi: 1.0
    unit: m/s
    reason: cruising speed of the average ABU on a clear straight; the study's riders took 20-34 s over 8-12 m courses with
      corners
    sd: 0.10777015917264791
    prior_sd: 0.17320508075688773
    identified: false
  reaction_delay:
    value: 0.182686
    lo: 0.1
    hi: 0.45
    unit: s
    reason: mean perception-to-intent delay of the average ABU; human choice reaction times lie in 0.15-0.4 s
    sd: 0.035425990282458186
    prior_sd: 0.10103629710818451
    identified: true
  brake_judgement:
    value: 1.285533
    lo: 0.5
    hi: 1.3
    unit: ''
    reason: judged over true braking distance (< 1 brakes late)
    sd: 0.17944128593506473
    prior_sd: 0.23094010767585033
    identified: false
  steering_gain:
    value: 0.951896
    lo: 0.5
    hi: 1.6
    unit: ''
    reason: weight of the cross-track correction in the steering
    sd: 0.15193581205070303
    prior_sd: 0.3175426480542942
    identified: true
  preview:
    value: 0.904192
    lo: 0.4
    hi: 1.6
    unit: s
    reason: lookahead along the route per m/s of speed
    sd: 0.12836382347509298
    prior_sd: 0.3464101615137755
    identified: true
  jitter:
    value: 0.3
    lo: 0.3
    hi: 1.5
    unit: Nm
    reason: SD of the torso torque noise; a torque of several Nm moves a ballbot by 0.1 m/s, far beyond the straight lines
      riders held in 0.7 m paths
    sd: 0.08975282709634125
    prior_sd: 0.34641016151377546
    identified: true
  decel:
    value: 0.443186
    lo: 0.2
    hi: 0.8
    unit: m/s^2
    reason: deceleration a rider plans to brake with; a seated rider on a ballbot accepts well under 0.1 g
    sd: 0.08518606525030155
    prior_sd: 0.17320508075688776
    identified: true
  lat_accel:
    value: 0.661065
    lo: 0.15
    hi: 0.8
    unit: m/s^2
    reason: lateral acceleration a rider accepts in a turn
    sd: 0.1041184453489437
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
    sd: 0.22686484160488052
    prior_sd: 0.8660254037844387
    identified: true
  feedback_gain:
    value: 0.1
    lo: 0.1
    hi: 0.8
    unit: ''
    reason: extra lean per unit of (intended - actual) speed / max speed
    sd: 0.10772647283977543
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
    sd: 0.7936243026412096
    prior_sd: 1.0103629710818451
    identified: false
  anticipation:
    value: 0.796815
    lo: 0.2
    hi: 1.2
    unit: s
    reason: how far beyond the reaction delay the rider predicts the robot's cross-track error; 0 s doubles collisions, beyond
      1 s riders overshoot
    sd: 0.033664771218816024
    prior_sd: 0.2886751345948129
    identified: true
  heading_lead:
    value: 0.462005
    lo: 0.1
    hi: 1.0
    unit: m
    reason: how far beyond the lookahead the rider's heading point lies
    sd: 0.06776814090327068
    prior_sd: 0.2598076211353316
    identified: true
  room_time:
    value: 0.145676
    lo: 0.04
    hi: 0.2
    unit: s
    reason: 'a spot with room x beside the robot is passed at x / room_time at most (0.05 m of room: 1.25 to 0.25 m/s)'
    sd: 0.0039669840076204796
    prior_sd: 0.046188021535170064
    identified: true
  lateral_gain:
    value: 0.681427
    lo: 0.2
    hi: 1.2
    unit: 1/s
    reason: sideways correction per m of predicted cross-track error
    sd: 0.042562874553521646
    prior_sd: 0.2886751345948129
    identified: true
  yaw_damping:
    value: 0.945561
    lo: 0.2
    hi: 1.2
    unit: s
    reason: twist eased off per rad/s of yaw rate already under way
    sd: 0.21031531842189943
    prior_sd: 0.2886751345948129
    identified: false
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
- - 0.011614407208097867
  - -0.005028270508756342
  - -8.314032680716008e-06
  - 0.0009699774175094141
  - 0.00097241400368784
  - -0.0019208575853116635
  - -0.0011893467681973265
  - 0.0016677359736571537
  - -0.002776756300343029
  - -0.00490069504044701
  - -0.019630660444339122
  - 0.004523953856196944
  - -0.005676040426001584
  - -0.0011174210265533571
  - 0.0020926083189779093
  - -0.008467753642796035
- - -0.005028270508756342
  - 0.010840650661880976
  - 6.343706539273979e-05
  - 9.380119146893936e-05
  - -0.0004390475099882489
  - 0.003198312341199936
  - 0.0006575023543825975
  - -0.0007560610982026738
  - -0.0012432851296572782
  - -0.0033214502321994585
  - 0.0013987385364732418
  - -0.0013895616106972416
  - 0.0020680509449227686
  - -0.004193051201309936
  - -0.005091649704375885
  - 0.010506673045811144
- - -8.314032680716008e-06
  - 6.343706539273979e-05
  - 1.5736962116716642e-05
  - 2.049100137297567e-05
  - 4.638367022178292e-06
  - -2.3263731351383084e-05
  - 6.6446798365151665e-06
  - -3.427425466283355e-05
  - -3.081819047765492e-05
  - -5.946313042088009e-05
  - 0.0001314180780118337
  - -0.00011132757597774444
  - 9.876620412477878e-05
  - -5.7145437342071e-05
  - 2.0808451379364822e-05
  - -6.442293242041766e-05
- - 0.0009699774175094141
  - 9.380119146893936e-05
  - 2.049100137297567e-05
  - 0.0011333168212152235
  - -0.0001042805689743095
  - -4.353433587055424e-05
  - 2.3206819269117737e-05
  - 0.00015009028712153238
  - -0.0014123456859465714
  - -0.0015967781333364758
  - 0.006164137487082367
  - 0.0015760152790786647
  - -0.004298580574739084
  - -0.0002874367730283894
  - 0.00047176681255612176
  - 0.0014744935528915068
- - 0.00097241400368784
  - -0.0004390475099882489
  - 4.638367022178292e-06
  - -0.0001042805689743095
  - 0.0012550007874928216
  - -0.0011586719282869213
  - -0.000435780641603188
  - -3.076681738221319e-06
  - 0.002131078404906055
  - -0.0004065601220809463
  - -0.013879442153347212
  - -0.0008347132943591096
  - 0.002119467053963304
  - -1.7013960168239165e-05
  - 0.0023046428267804436
  - 0.001432619528066149
- - -0.0019208575853116635
  - 0.003198312341199936
  - -2.3263731351383084e-05
  - -4.353433587055424e-05
  - -0.0011586719282869213
  - 0.004592520921485549
  - 8.131252145599592e-05
  - -7.559719217277292e-05
  - -0.0022668629770378973
  - -0.0012968989748451854
  - 0.019298549179554814
  - 0.004874069047460455
  - -0.006761983379027338
  - -0.0019321544367401824
  - -0.007386790074083338
  - 0.005827599720647353
- - -0.0011893467681973265
  - 0.0006575023543825975
  - 6.6446798365151665e-06
  - 2.3206819269117737e-05
  - -0.000435780641603188
  - 8.131252145599592e-05
  - 0.0018115982902588207
  - -0.00023555858900268852
  - -0.00012836958356320246
  - 0.0021159001817459343
  - 0.004445750733258685
  - -0.0034903231577209466
  - 0.0020454922900585634
  - -0.0010010001170808551
  - -0.0013933158963802452
  - -0.0021800642362630467
- - 0.0016677359736571537
  - -0.0007560610982026738
  - -3.427425466283355e-05
  - 0.00015009028712153238
  - -3.076681738221319e-06
  - -7.559719217277292e-05
  - -0.00023555858900268852
  - 0.008055569971785727
  - -0.0006521229936335027
  - -0.0014875178966658395
  - -0.024981081651941628
  - 0.003388255427046816
  - -0.00458639569650349
  - -0.0005958210940491182
  - -0.0008742150403129145
  - 0.0037133894911285017
- - -0.002776756300343029
  - -0.0012432851296572782
  - -3.081819047765492e-05
  - -0.0014123456859465714
  - 0.002131078404906055
  - -0.0022668629770378973
  - -0.00012836958356320246
  - -0.0006521229936335027
  - 0.03219917509802966
  - 0.004271702835265926
  - -0.013369074098085774
  - -0.010106680182909507
  - 0.017712358229676456
  - 0.00646935289909269
  - 0.0058212062172008465
  - 0.0020337264704807442
- - -0.00490069504044701
  - -0.0033214502321994585
  - -5.946313042088009e-05
  - -0.0015967781333364758
  - -0.0004065601220809463
  - -0.0012968989748451854
  - 0.0021159001817459343
  - -0.0014875178966658395
  - 0.004271702835265926
  - 0.011604992950498874
  - 0.0029147507845870154
  - -0.008860483008496784
  - 0.010190689208191522
  - 0.0008436387639225867
  - 0.0009178367117867506
  - -0.008953098351451142
- - -0.019630660444339122
  - 0.0013987385364732418
  - 0.0001314180780118337
  - 0.006164137487082367
  - -0.013879442153347212
  - 0.019298549179554814
  - 0.004445750733258685
  - -0.024981081651941628
  - -0.013369074098085774
  - 0.0029147507845870154
  - 0.6298395337427464
  - 0.02365617740293193
  - -0.05731263540725545
  - 0.004629633276521834
  - -0.03093549533948331
  - -0.0024658319443718628
- - 0.004523953856196944
  - -0.0013895616106972416
  - -0.00011132757597774444
  - 0.0015760152790786647
  - -0.0008347132943591096
  - 0.004874069047460455
  - -0.0034903231577209466
  - 0.003388255427046816
  - -0.010106680182909507
  - -0.008860483008496784
  - 0.02365617740293193
  - 0.023084490983506557
  - -0.03089303252620679
  - 0.00013410028518599099
  - -0.0069862715862810485
  - 0.011655081178737786
- - -0.005676040426001584
  - 0.0020680509449227686
  - 9.876620412477878e-05
  - -0.004298580574739084
  - 0.002119467053963304
  - -0.006761983379027338
  - 0.0020454922900585634
  - -0.00458639569650349
  - 0.017712358229676456
  - 0.010190689208191522
  - -0.05731263540725545
  - -0.03089303252620679
  - 0.05146765635640752
  - 0.001565127177017741
  - 0.010943893135772025
  - -0.014867441555026919
- - -0.0011174210265533571
  - -0.004193051201309936
  - -5.7145437342071e-05
  - -0.0002874367730283894
  - -1.7013960168239165e-05
  - -0.0019321544367401824
  - -0.0010010001170808551
  - -0.0005958210940491182
  - 0.00646935289909269
  - 0.0008436387639225867
  - 0.004629633276521834
  - 0.00013410028518599099
  - 0.001565127177017741
  - 0.007256665712828632
  - 0.004464879638245283
  - -0.0009760715663856118
- - 0.0020926083189779093
  - -0.005091649704375885
  - 2.0808451379364822e-05
  - 0.00047176681255612176
  - 0.0023046428267804436
  - -0.007386790074083338
  - -0.0013933158963802452
  - -0.0008742150403129145
  - 0.0058212062172008465
  - 0.0009178367117867506
  - -0.03093549533948331
  - -0.0069862715862810485
  - 0.010943893135772025
  - 0.004464879638245283
  - 0.016477271177144835
  - -0.004321027414471091
- - -0.008467753642796035
  - 0.010506673045811144
  - -6.442293242041766e-05
  - 0.0014744935528915068
  - 0.001432619528066149
  - 0.005827599720647353
  - -0.0021800642362630467
  - 0.0037133894911285017
  - 0.0020337264704807442
  - -0.008953098351451142
  - -0.0024658319443718628
  - 0.011655081178737786
  - -0.014867441555026919
  - -0.0009760715663856118
  - -0.004321027414471091
  - 0.04423253316290495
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
  simulated: 31.58684588074684
  low: 29.868708455440387
  high: 33.304983306053295
  paper: 25.9
  paper_se: 2.5
  within_2se: false
- cell: Tc sc
  simulated: 35.37269287705421
  low: 33.633759394979975
  high: 37.11162635912845
  paper: 25.9
  paper_se: 2.6
  within_2se: false
- cell: Tc STW
  simulated: 30.792857599258422
  low: 29.099039446922887
  high: 32.48667575159396
  paper: 26.3
  paper_se: 1.5
  within_2se: false
- cell: Tc STN
  simulated: 45.6058812379837
  low: 43.7825344185791
  high: 47.42922805738831
  paper: 34.3
  paper_se: 3.7
  within_2se: false
- cell: Tc ZZW
  simulated: 26.116857612133025
  low: 24.621210593111126
  high: 27.612504631154923
  paper: 19.6
  paper_se: 2.7
  within_2se: false
- cell: Tc ZZN
  simulated: 31.40348106622696
  low: 29.407058801254404
  high: 33.39990333119952
  paper: 23.3
  paper_se: 2.8
  within_2se: false
- cell: Ct no_sc
  simulated: 1.390625
  low: 0.9553426297325704
  high: 1.8259073702674296
  paper: 0.7
  paper_se: 0.1
  within_2se: false
- cell: Ct sc
  simulated: 0.44375000000000003
  low: 0.24188560959967054
  high: 0.6456143904003295
  paper: 0.3
  paper_se: 0.1
  within_2se: true
- cell: Ct STW
  simulated: 0.5625
  low: 0.29171919770128035
  high: 0.8332808022987197
  paper: 0.2
  paper_se: 0.1
  within_2se: false
- cell: Ct STN
  simulated: 1.68125
  low: 0.9220243393728207
  high: 2.440475660627179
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
  simulated: 0.078125
  low: -0.044889646230075575
  high: 0.20113964623007557
  paper: 0.2
  paper_se: 0.1
  within_2se: true
- cell: Cm STW
  simulated: 0.08125
  low: -0.006957696473267397
  high: 0.16945769647326742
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
  simulated: 2.1687499999999997
  low: 1.92704683463556
  high: 2.4104531653644394
  paper: 2.5
  paper_se: 0.4
  within_2se: true
- cell: Ci sc
  simulated: 0.678125
  low: 0.17641240936409408
  high: 1.179837590635906
  paper: 0.9
  paper_se: 0.2
  within_2se: true
- cell: Ci STW
  simulated: 0.8062500000000001
  low: 0.756193869366602
  high: 0.8563061306333982
  paper: 0.6
  paper_se: 0.2
  within_2se: true
- cell: Ci STN
  simulated: 1.83125
  low: 0.9984665989140318
  high: 2.6640334010859683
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
      preferred_speed: 0.7067452944122777
      lat_accel: 0.4923886300991022
      room_time: 0.12318387313212042
      anticipation: 0.6395977589835867
      reaction_delay: 0.20060815608156038
      heading_lead: 0.32700533517006103
      lateral_gain: 0.7954633809246886
      jitter: 0.3321969836466587
      brake_judgement: 0.6914460832500586
      feedback_gain: 0.5599945413942229
      compliance: 1.0851897657638174
      steering_gain: 0.8281943564387773
      torso_wn_max: 5.05490468425336
      decel: 0.6025371838321921
      preview: 0.8199636311949671
      yaw_damping: 0.9930696537759041
    cost_on_three_courses: 941.7388402955247
    start: centre of each declared range
    iterations: 2
    Ci:
      predicted: 4.84375
      low: -1.279544207326663
      high: 10.967044207326662
      paper: 0.6
      paper_se: 0.2
      within_2se: false
    Tc:
      predicted: 32.572949862480165
      low: 28.7537944773803
      high: 36.392105247580034
      paper: 26.3
      paper_se: 1.5
      within_2se: false
  STN:
    theta:
      preferred_speed: 0.6461600691936478
      lat_accel: 0.4044154613012801
      room_time: 0.15042864330316902
      anticipation: 0.6400642356745913
      reaction_delay: 0.29956394045557955
      heading_lead: 0.4426902019493507
      lateral_gain: 0.6250620046634573
      jitter: 0.44194849472102815
      brake_judgement: 0.9366715903393946
      feedback_gain: 0.42052337449979954
      compliance: 0.8359318121144318
      steering_gain: 0.9841017945046339
      torso_wn_max: 4.432237164108377
      decel: 0.5684666567914215
      preview: 0.8569852522448219
      yaw_damping: 0.8207955534298299
    cost_on_three_courses: 203.31144081664144
    start: centre of each declared range
    iterations: 2
    Ci:
      predicted: 2.3625
      low: -1.3195301926300775
      high: 6.044530192630077
      paper: 3.0
      paper_se: 0.4
      within_2se: true
    Tc:
      predicted: 47.89808955192566
      low: 39.53131812274757
      high: 56.264860981103745
      paper: 34.3
      paper_se: 3.7
      within_2se: false
  ZZW:
    theta:
      preferred_speed: 0.5811798342534853
      lat_accel: 0.5248724910339958
      room_time: 0.12956657966574517
      anticipation: 0.6250578104519265
      reaction_delay: 0.17187518994842488
      heading_lead: 0.4180093776955461
      lateral_gain: 0.6826107578228862
      jitter: 0.566436975444315
      brake_judgement: 0.5
      feedback_gain: 0.4246786915063674
      compliance: 0.09214300783092294
      steering_gain: 0.9395667060308541
      torso_wn_max: 4.3597946999408705
      decel: 0.279929141966619
      preview: 0.773152501743259
      yaw_damping: 1.2
    cost_on_three_courses: 863.6859904605705
    start: centre of each declared range
    iterations: 2
    Ci:
      predicted: 1.31875
      low: -0.39362212859590806
      high: 3.031122128595908
      paper: 0.8
      paper_se: 0.2
      within_2se: false
    Tc:
      predicted: 28.212954545021056
      low: 25.68660182101137
      high: 30.739307269030743
      paper: 19.6
      paper_se: 2.7
      within_2se: false
  ZZN:
    theta:
      preferred_speed: 0.6321178268040378
      lat_accel: 0.6462648126078454
      room_time: 0.12155251407504458
      anticipation: 0.6315076595647976
      reaction_delay: 0.24390799170329416
      heading_lead: 0.4394323713724609
      lateral_gain: 0.5814096109803929
      jitter: 0.5644544155550453
      brake_judgement: 0.6193333812826366
      feedback_gain: 0.3873613022258232
      compliance: 0.5973403048415697
      steering_gain: 0.9387307331270683
      torso_wn_max: 4.404240579729391
      decel: 0.7613796361513371
      preview: 0.9660016329484475
      yaw_damping: 1.1289059875125136
    cost_on_three_courses: 1043.2196153261593
    start: centre of each declared range
    iterations: 2
    Ci:
      predicted: 4.8625
      low: -0.0893880929770976
      high: 9.814388092977097
      paper: 2.5
      paper_se: 0.5
      within_2se: false
    Tc:
      predicted: 30.648887264728547
      low: 26.579862731710733
      high: 34.71791179774636
      paper: 23.3
      paper_se: 2.8
      within_2se: false
provenance:
  command: pure-jax calibrate --calibration docs/calibration_runs/3_sixteen_more.yaml --iterations 1 --no-progress
    --out pure_jax/rider/calibration.yaml
  commit: 7d830a8
  started_from: docs/calibration_runs/3_sixteen_more.yaml
  date: 2026-12-25 05:27 UTC
  machine: AMD EPYC; 2 cores; JAX 0.10.2
  seconds: 2808.8
  trials: 175360
  populations: 4
  riders_per_population: 20
  trials_per_rider_course_mode: 1
  population_seeds: 7000000+p
  iterations: 1
  fd_step: 0.08
  history:
  - iteration: 0
    theta:
    - 0.776649
    - 0.694848
    - 0.145031
    - 0.795119
    - 0.172093
    - 0.462062
    - 0.679696
    - 0.3
    - 1.3
    - 0.107261
    - -0.415999
    - 0.951937
    - 3.533121
    - 0.434801
    - 0.876508
    - 0.97511
    cost: 264.3993838942201
    trial_costs:
    - 760.3397598170561
    - 353.58621488956044
    - 245.795227122327
    - 246.79938003434194
    accepted: true
  - iteration: 1
    theta:
    - 0.7393501698027936
    - 0.6610646381312374
    - 0.14567551324074
    - 0.7968147143230072
    - 0.18268619549281725
    - 0.4620053816298171
    - 0.6814272549075008
    - 0.3
    - 1.285532593510502
    - 0.1
    - -0.9069293136020855
    - 0.9518962201504853
    - 3.527046630016555
    - 0.4431857721621561
    - 0.9041920477649985
    - 0.9455614361624465
    cost: 245.795227122327
  leave_one_course_out_iterations: 2
  covariance: 'sandwich: the paper''s SEs and the draw of simulated riders (a bootstrap over riders, 400 draws), with a uniform
    prior over each range'
  method: Levenberg-Marquardt, forward-difference Jacobian under common random numbers
residuals:
  Tc no_sc: 2.274738352298736
  Tc sc: 3.643343414251621
  Tc STW: 2.9952383995056144
  Tc STN: 3.0556435778334334
  Tc ZZW: 2.4136509674566753
  Tc ZZN: 2.8941003807953427
  Ct no_sc: 6.90625
  Ct sc: 1.4375000000000004
  Ct STW: 3.6249999999999996
  Ct STN: 5.812499999999998
  Ct ZZW: 0.8749999999999997
  Ct ZZN: 5.374999999999999
  Cm no_sc: -3.40625
  Cm sc: -1.21875
  Cm STW: -0.37500000000000006
  Cm STN: -5.499999999999999
  Cm ZZW: -0.9375
  Cm ZZN: -0.8124999999999999
  Ci no_sc: -0.8281250000000007
  Ci sc: -1.1093750000000002
  Ci STW: 1.0312500000000007
  Ci STN: -2.9218749999999996
  Ci ZZW: -0.9687499999999999
  Ci ZZN: -0.09999999999999964
  halving STW: 0.0
  halving STN: 0.0
  halving ZZW: 0.0
  halving ZZN: 0.0
  groups Tc no_sc: -0.7204598450660711
  groups Tc sc: -0.6473885751687574
  groups Ci no_sc: -1.6249999999999993
  groups Ci sc: 1.765625
  weave sc: 0.6085029936017137
  tc change: 1.9855176759353637
  unfinished no_sc: 0.0
  unfinished sc: 0.0
target: the paper's Table II and text findings
