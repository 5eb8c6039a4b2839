format: pure-jax calibration 1
constants:
  preferred_speed:
    value: 0.737724
    lo: 0.4
    hi: 1.0
    unit: m/s
    reason: cruising speed of the average ABU on a clear straight; the study's riders took 20-34 s over 8-12 m courses with
      corners
    sd: 0.09818265767019846
    prior_sd: 0.17320508075688773
    identified: false
  reaction_delay:
    value: 0.178336
    lo: 0.1
    hi: 0.45
    unit: s
    reason: mean perception-to-intent delay of the average ABU; human choice reaction times lie in 0.15-0.4 s
    sd: 0.034767262672390706
    prior_sd: 0.10103629710818451
    identified: true
  brake_judgement:
    value: 1.299586
    lo: 0.5
    hi: 1.3
    unit: ''
    reason: judged over true braking distance (< 1 brakes late)
    sd: 0.20533212887242425
    prior_sd: 0.23094010767585033
    identified: false
  steering_gain:
    value: 0.949681
    lo: 0.5
    hi: 1.6
    unit: ''
    reason: weight of the cross-track correction in the steering
    sd: 0.1923293383510042
    prior_sd: 0.3175426480542942
    identified: false
  preview:
    value: 0.893652
    lo: 0.4
    hi: 1.6
    unit: s
    reason: lookahead along the route per m/s of speed
    sd: 0.1754679299319201
    prior_sd: 0.3464101615137755
    identified: false
  jitter:
    value: 0.3
    lo: 0.3
    hi: 1.5
    unit: Nm
    reason: SD of the torso torque noise; a torque of several Nm moves a ballbot by 0.1 m/s, far beyond the straight lines
      riders held in 0.7 m paths
    sd: 0.07800101087436753
    prior_sd: 0.34641016151377546
    identified: true
  decel:
    value: 0.433009
    lo: 0.2
    hi: 0.8
    unit: m/s^2
    reason: deceleration a rider plans to brake with; a seated rider on a ballbot accepts well under 0.1 g
    sd: 0.07625192292937953
    prior_sd: 0.17320508075688776
    identified: true
  lat_accel:
    value: 0.651336
    lo: 0.15
    hi: 0.8
    unit: m/s^2
    reason: lateral acceleration a rider accepts in a turn
    sd: 0.12124700833663311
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
    value: 3.525631
    lo: 3.0
    hi: 6.0
    unit: rad/s
    reason: the fastest torso in the population; voluntary trunk movements stay below about 1 Hz (6 rad/s)
    sd: 0.1510094742698686
    prior_sd: 0.8660254037844387
    identified: true
  feedback_gain:
    value: 0.1
    lo: 0.1
    hi: 0.8
    unit: ''
    reason: extra lean per unit of (intended - actual) speed / max speed
    sd: 0.128862821890741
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
    value: -0.964541
    lo: -1.5
    hi: 2.0
    unit: logit
    reason: 'logit of the average ABU''s compliance (0: fights the controller''s counter-lean, 1: yields to it)'
    sd: 0.8930973237308758
    prior_sd: 1.0103629710818451
    identified: false
  anticipation:
    value: 0.792825
    lo: 0.2
    hi: 1.2
    unit: s
    reason: how far beyond the reaction delay the rider predicts the robot's cross-track error; 0 s doubles collisions, beyond
      1 s riders overshoot
    sd: 0.041877861014934604
    prior_sd: 0.2886751345948129
    identified: true
  heading_lead:
    value: 0.456128
    lo: 0.1
    hi: 1.0
    unit: m
    reason: how far beyond the lookahead the rider's heading point lies
    sd: 0.09014322990246616
    prior_sd: 0.2598076211353316
    identified: true
  room_time:
    value: 0.146158
    lo: 0.04
    hi: 0.2
    unit: s
    reason: 'a spot with room x beside the robot is passed at x / room_time at most (0.05 m of room: 1.25 to 0.25 m/s)'
    sd: 0.014474284942669571
    prior_sd: 0.046188021535170064
    identified: true
  lateral_gain:
    value: 0.67934
    lo: 0.2
    hi: 1.2
    unit: 1/s
    reason: sideways correction per m of predicted cross-track error
    sd: 0.13571249538842386
    prior_sd: 0.2886751345948129
    identified: true
  yaw_damping:
    value: 0.954266
    lo: 0.2
    hi: 1.2
    unit: s
    reason: twist eased off per rad/s of yaw rate already under way
    sd: 0.16632915454386504
    prior_sd: 0.2886751345948129
    identified: false
  sc_room_fraction:
    value: 0.793696
    lo: 0.4
    hi: 1.0
    unit: ''
    reason: 'the share of their own room time a rider keeps with the node''s speed assistance on: riders leave part of the
      distance keeping to an assistance they trust (1: none); the study''s riders rode as fast with shared control as without
      it'
    sd: 0.11336629490479248
    prior_sd: 0.17320508075688773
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
- sc_room_fraction
covariance:
- - 0.00963983426718338
  - -0.0035533235506929658
  - -7.932624864599567e-05
  - 1.610903256077398e-05
  - 0.0007377533704564259
  - -0.00017311221854235994
  - -0.0035060948088242055
  - 0.0007809428791992036
  - 0.0055985627419614225
  - -0.001129166517302623
  - 0.03598959611745557
  - 0.006461748832591094
  - -0.0048020802097930365
  - -0.0011267955889959862
  - -0.0005258898254955464
  - 0.00039168680516433194
  - -0.002543536745490922
- - -0.0035533235506929658
  - 0.014700837030583579
  - 0.00025591838261763847
  - 0.000902689922109153
  - 0.0013257539011741677
  - -0.004177318875154455
  - 0.001908047529132528
  - -0.000869743178060059
  - 0.003230903733221953
  - -0.009165591994882904
  - -0.01864100149214332
  - -0.003780753876188689
  - 0.0022451841851555
  - -0.002821200601795906
  - 0.006863307685067214
  - -0.004964489174655622
  - 0.0018456352866427002
- - -7.932624864599567e-05
  - 0.00025591838261763847
  - 0.0002095049246015911
  - 1.6302465614056413e-05
  - 7.366753611133017e-05
  - -0.0002879237737611571
  - 0.0004521955847559033
  - 0.00029944475499426497
  - -0.00013291906720786252
  - -0.0004406535622955781
  - 0.001654991483558754
  - -0.0008970072001419556
  - 0.0007887552160937257
  - 0.00016549905272319077
  - 0.0005387245841751616
  - -0.0009304012493132191
  - -0.0008958934425929968
- - 1.610903256077398e-05
  - 0.000902689922109153
  - 1.6302465614056413e-05
  - 0.0017537552431861796
  - -0.0005217386626805545
  - -0.0003083543906084557
  - 0.00021041681990912215
  - -0.0007781203150252622
  - 0.0015427872426791393
  - 0.0005162534438225491
  - -0.004082973613900923
  - -0.00010090969778739158
  - -0.0014244556095535277
  - -0.00010478399979647866
  - 0.001402973977704784
  - -0.0032124916425735938
  - 0.0009617369420020847
- - 0.0007377533704564259
  - 0.0013257539011741677
  - 7.366753611133017e-05
  - -0.0005217386626805545
  - 0.0012087625537310122
  - -0.0012750317063056796
  - -2.6773682745617538e-05
  - 0.00012177124886966677
  - 0.002496557294199522
  - -0.0014656856787908733
  - 0.0006113729943765976
  - -0.00029984087161547034
  - 0.0004314937778803706
  - -0.0006811709629134081
  - 0.0017149646281090487
  - 0.000952480596276752
  - -0.0005066281218655665
- - -0.00017311221854235994
  - -0.004177318875154455
  - -0.0002879237737611571
  - -0.0003083543906084557
  - -0.0012750317063056796
  - 0.00812580189724887
  - 0.00495285933032142
  - -0.0004271577932865386
  - -0.000512632449606646
  - 0.0019655633049499906
  - 0.026074509554314083
  - -0.005622313969527063
  - 0.0015711442253540766
  - -0.00043792381736130776
  - -0.014299212848819277
  - 0.0033057946197408887
  - 0.0031319904958548505
- - -0.0035060948088242055
  - 0.001908047529132528
  - 0.0004521955847559033
  - 0.00021041681990912215
  - -2.6773682745617538e-05
  - 0.00495285933032142
  - 0.01841788140455297
  - 0.002146548360801987
  - 0.0008441652353941066
  - -0.0033613875817296314
  - -0.008068460063023369
  - -0.024583635287132304
  - 0.008720849166264193
  - -0.00040179866747392143
  - -0.01143302993707412
  - -0.0029698620085426754
  - -0.0015133298575836624
- - 0.0007809428791992036
  - -0.000869743178060059
  - 0.00029944475499426497
  - -0.0007781203150252622
  - 0.00012177124886966677
  - -0.0004271577932865386
  - 0.002146548360801987
  - 0.006084157697423202
  - 0.0027987921087491005
  - -0.0013131063434741095
  - -0.014273619195772209
  - -0.002817581935372063
  - 0.0032253680787228535
  - 0.0003742024657596529
  - -0.0010499444292469038
  - 0.0038133724702707076
  - -0.002403315252611623
- - 0.0055985627419614225
  - 0.003230903733221953
  - -0.00013291906720786252
  - 0.0015427872426791393
  - 0.002496557294199522
  - -0.000512632449606646
  - 0.0008441652353941066
  - 0.0027987921087491005
  - 0.04216128314728183
  - 0.005265654078182572
  - -0.0004811453619955101
  - 0.0014641360931384375
  - -0.006034717014648054
  - 0.003325542116251871
  - -0.000501123310627759
  - 0.005045702279787283
  - 0.0017559247508450373
- - -0.001129166517302623
  - -0.009165591994882904
  - -0.0004406535622955781
  - 0.0005162534438225491
  - -0.0014656856787908733
  - 0.0019655633049499906
  - -0.0033613875817296314
  - -0.0013131063434741095
  - 0.005265654078182572
  - 0.016605626865644835
  - -0.018829832283818633
  - 0.005420425120190262
  - -0.005832334529305835
  - 0.00478884646710518
  - -0.0019147028724117087
  - 0.0031395398874253357
  - -0.00015384440548107947
- - 0.03598959611745557
  - -0.01864100149214332
  - 0.001654991483558754
  - -0.004082973613900923
  - 0.0006113729943765976
  - 0.026074509554314083
  - -0.008068460063023369
  - -0.014273619195772209
  - -0.0004811453619955101
  - -0.018829832283818633
  - 0.7976228296552528
  - 0.009572883386817464
  - 0.00020291877274333363
  - -0.0028869252212993172
  - -0.04309734034134795
  - -0.024638006022694257
  - 0.007985566484304648
- - 0.006461748832591094
  - -0.003780753876188689
  - -0.0008970072001419556
  - -0.00010090969778739158
  - -0.00029984087161547034
  - -0.005622313969527063
  - -0.024583635287132304
  - -0.002817581935372063
  - 0.0014641360931384375
  - 0.005420425120190262
  - 0.009572883386817464
  - 0.036990574390535054
  - -0.018369215024679295
  - 0.000718300441873993
  - 0.012130606108973385
  - 0.004759078364429443
  - 0.0019242155182967215
- - -0.0048020802097930365
  - 0.0022451841851555
  - 0.0007887552160937257
  - -0.0014244556095535277
  - 0.0004314937778803706
  - 0.0015711442253540766
  - 0.008720849166264193
  - 0.0032253680787228535
  - -0.006034717014648054
  - -0.005832334529305835
  - 0.00020291877274333363
  - -0.018369215024679295
  - 0.02280386131926211
  - -0.0005301552629757533
  - -0.0036037083220294037
  - 0.001653354561312913
  - -0.0026486836738939742
- - -0.0011267955889959862
  - -0.002821200601795906
  - 0.00016549905272319077
  - -0.00010478399979647866
  - -0.0006811709629134081
  - -0.00043792381736130776
  - -0.00040179866747392143
  - 0.0003742024657596529
  - 0.003325542116251871
  - 0.00478884646710518
  - -0.0028869252212993172
  - 0.000718300441873993
  - -0.0005301552629757533
  - 0.005814355750428035
  - 0.0011531046527991388
  - -0.0021868894569686196
  - -0.0015625696485524897
- - -0.0005258898254955464
  - 0.006863307685067214
  - 0.0005387245841751616
  - 0.001402973977704784
  - 0.0017149646281090487
  - -0.014299212848819277
  - -0.01143302993707412
  - -0.0010499444292469038
  - -0.000501123310627759
  - -0.0019147028724117087
  - -0.04309734034134795
  - 0.012130606108973385
  - -0.0036037083220294037
  - 0.0011531046527991388
  - 0.030788994434593216
  - -0.009788077294705592
  - -0.002335235384655729
- - 0.00039168680516433194
  - -0.004964489174655622
  - -0.0009304012493132191
  - -0.0032124916425735938
  - 0.000952480596276752
  - 0.0033057946197408887
  - -0.0029698620085426754
  - 0.0038133724702707076
  - 0.005045702279787283
  - 0.0031395398874253357
  - -0.024638006022694257
  - 0.004759078364429443
  - 0.001653354561312913
  - -0.0021868894569686196
  - -0.009788077294705592
  - 0.02766538765127694
  - 0.0011792843814624658
- - -0.002543536745490922
  - 0.0018456352866427002
  - -0.0008958934425929968
  - 0.0009617369420020847
  - -0.0005066281218655665
  - 0.0031319904958548505
  - -0.0015133298575836624
  - -0.002403315252611623
  - 0.0017559247508450373
  - -0.00015384440548107947
  - 0.007985566484304648
  - 0.0019242155182967215
  - -0.0026486836738939742
  - -0.0015625696485524897
  - -0.002335235384655729
  - 0.0011792843814624658
  - 0.012851916820440379
identified:
- room_time
- anticipation
- reaction_delay
- heading_lead
- lateral_gain
- jitter
- torso_wn_max
- decel
loose:
- preferred_speed
- lat_accel
- brake_judgement
- feedback_gain
- compliance
- steering_gain
- preview
- yaw_damping
- sc_room_fraction
cells:
- cell: Tc no_sc
  simulated: 31.663936573266984
  low: 29.950761240543915
  high: 33.377111905990056
  paper: 25.9
  paper_se: 2.5
  within_2se: false
- cell: Tc sc
  simulated: 32.45116277337075
  low: 30.75121857543761
  high: 34.15110697130389
  paper: 25.9
  paper_se: 2.6
  within_2se: false
- cell: Tc STW
  simulated: 30.65953584909439
  low: 28.814981964647124
  high: 32.504089733541655
  paper: 26.3
  paper_se: 1.5
  within_2se: false
- cell: Tc STN
  simulated: 41.70633068084717
  low: 39.947095058032005
  high: 43.46556630366233
  paper: 34.3
  paper_se: 3.7
  within_2se: false
- cell: Tc ZZW
  simulated: 25.592588472366334
  low: 24.190432508936976
  high: 26.994744435795692
  paper: 19.6
  paper_se: 2.7
  within_2se: false
- cell: Tc ZZN
  simulated: 30.27174369096756
  low: 28.378916298612744
  high: 32.16457108332238
  paper: 23.3
  paper_se: 2.8
  within_2se: false
- cell: Ct no_sc
  simulated: 1.375
  low: 0.8089124393565212
  high: 1.9410875606434788
  paper: 0.7
  paper_se: 0.1
  within_2se: false
- cell: Ct sc
  simulated: 0.48125
  low: 0.17119107351249302
  high: 0.7913089264875071
  paper: 0.3
  paper_se: 0.1
  within_2se: true
- cell: Ct STW
  simulated: 0.65
  low: 0.29271222750309456
  high: 1.0072877724969054
  paper: 0.2
  paper_se: 0.1
  within_2se: false
- cell: Ct STN
  simulated: 1.65625
  low: 0.7712624980105304
  high: 2.5412375019894697
  paper: 1.1
  paper_se: 0.1
  within_2se: false
- cell: Ct ZZW
  simulated: 0.26875
  low: 0.15448898643783904
  high: 0.38301101356216094
  paper: 0.2
  paper_se: 0.1
  within_2se: true
- cell: Ct ZZN
  simulated: 1.1375
  low: 0.7736290946934345
  high: 1.5013709053065654
  paper: 0.6
  paper_se: 0.1
  within_2se: false
- cell: Cm no_sc
  simulated: 0.253125
  low: 0.20339927647994208
  high: 0.30285072352005793
  paper: 0.6
  paper_se: 0.1
  within_2se: false
- cell: Cm sc
  simulated: 0.1
  low: -0.06158947503010412
  high: 0.2615894750301041
  paper: 0.2
  paper_se: 0.1
  within_2se: true
- cell: Cm STW
  simulated: 0.06875
  low: -0.030701447040115862
  high: 0.16820144704011586
  paper: 0.1
  paper_se: 0.0
  within_2se: false
- cell: Cm STN
  simulated: 0.05
  low: -0.06251646816140917
  high: 0.1625164681614092
  paper: 0.6
  paper_se: 0.1
  within_2se: false
- cell: Cm ZZW
  simulated: 0.15
  low: 0.008419882356658026
  high: 0.29158011764334196
  paper: 0.2
  paper_se: 0.1
  within_2se: true
- cell: Cm ZZN
  simulated: 0.4375
  low: 0.3322504814425371
  high: 0.5427495185574629
  paper: 0.6
  paper_se: 0.2
  within_2se: true
- cell: Ci no_sc
  simulated: 2.134375
  low: 1.705809646509793
  high: 2.5629403534902067
  paper: 2.5
  paper_se: 0.4
  within_2se: true
- cell: Ci sc
  simulated: 0.7812500000000001
  low: 0.09597251728489675
  high: 1.4665274827151036
  paper: 0.9
  paper_se: 0.2
  within_2se: true
- cell: Ci STW
  simulated: 0.8562500000000001
  low: 0.7248134585712249
  high: 0.9876865414287752
  paper: 0.6
  paper_se: 0.2
  within_2se: true
- cell: Ci STN
  simulated: 1.80625
  low: 0.6650834658842406
  high: 2.947416534115759
  paper: 3.0
  paper_se: 0.4
  within_2se: false
- cell: Ci ZZW
  simulated: 0.71875
  low: 0.2578271430720197
  high: 1.1796728569279802
  paper: 0.8
  paper_se: 0.2
  within_2se: true
- cell: Ci ZZN
  simulated: 2.45
  low: 2.252427574992919
  high: 2.6475724250070813
  paper: 2.5
  paper_se: 0.5
  within_2se: true
findings:
  sc_halves_ci_every_course: 2
  tc_change_within_10pct: 4
  narrow_scores_higher_ci: 4
  no_sc_ci_in_study_range: 4
leave_one_course_out:
  STW:
    theta:
      preferred_speed: 0.7821477341732723
      lat_accel: 0.4753531485505589
      room_time: 0.12457905487090055
      anticipation: 0.6220515675146616
      reaction_delay: 0.16438565085357026
      heading_lead: 0.3928178431197954
      lateral_gain: 0.7299020795236039
      jitter: 0.3
      brake_judgement: 0.851805238964204
      feedback_gain: 0.4852714038517824
      compliance: 1.8616944077989948
      steering_gain: 0.7518463232443044
      torso_wn_max: 4.521008269392315
      decel: 0.6721442574625662
      preview: 0.6465369592489503
      yaw_damping: 0.6352439791409454
      sc_room_fraction: 0.7829924668996561
    cost_on_three_courses: 280.08462489516927
    start: centre of each declared range
    iterations: 6
    Ci:
      predicted: 5.0
      low: -2.715240111711543
      high: 12.715240111711543
      paper: 0.6
      paper_se: 0.2
      within_2se: false
    Tc:
      predicted: 31.082247650623323
      low: 27.774845073955326
      high: 34.38965022729132
      paper: 26.3
      paper_se: 1.5
      within_2se: false
  STN:
    theta:
      preferred_speed: 0.6441189110414163
      lat_accel: 0.4567836122684235
      room_time: 0.15590858119874318
      anticipation: 0.6882256845278819
      reaction_delay: 0.16541863005199622
      heading_lead: 0.5820456029310277
      lateral_gain: 0.6036520314877892
      jitter: 0.3
      brake_judgement: 1.1904752855480083
      feedback_gain: 0.13216424121302686
      compliance: -0.6218587709566376
      steering_gain: 0.9710356812155815
      torso_wn_max: 4.145174806380199
      decel: 0.5255328500372423
      preview: 0.7615248372536126
      yaw_damping: 1.0013334842626813
      sc_room_fraction: 0.6770234880732815
    cost_on_three_courses: 95.17856313421052
    start: centre of each declared range
    iterations: 6
    Ci:
      predicted: 2.8375
      low: -1.3445788536499648
      high: 7.019578853649964
      paper: 3.0
      paper_se: 0.4
      within_2se: true
    Tc:
      predicted: 41.82044775485992
      low: 32.28778463895994
      high: 51.3531108707599
      paper: 34.3
      paper_se: 3.7
      within_2se: false
  ZZW:
    theta:
      preferred_speed: 0.5729860077834904
      lat_accel: 0.4346379216199831
      room_time: 0.12447854996028869
      anticipation: 0.6207800875217908
      reaction_delay: 0.16430824687086865
      heading_lead: 0.4928786497738342
      lateral_gain: 0.6639130016736003
      jitter: 0.41240319818628646
      brake_judgement: 0.5813564591889713
      feedback_gain: 0.41242347806299084
      compliance: 0.47697805479050764
      steering_gain: 0.9130405808980564
      torso_wn_max: 4.302006553091966
      decel: 0.24408679279350062
      preview: 0.6580818078652138
      yaw_damping: 1.084807128043454
      sc_room_fraction: 0.7519346359235392
    cost_on_three_courses: 449.44727878174797
    start: centre of each declared range
    iterations: 6
    Ci:
      predicted: 0.84375
      low: -0.2736227096685153
      high: 1.9611227096685153
      paper: 0.8
      paper_se: 0.2
      within_2se: true
    Tc:
      predicted: 27.807519328594207
      low: 25.697423243475402
      high: 29.917615413713012
      paper: 19.6
      paper_se: 2.7
      within_2se: false
  ZZN:
    theta:
      preferred_speed: 0.522148422614304
      lat_accel: 0.8
      room_time: 0.12683650366763258
      anticipation: 0.656463598983318
      reaction_delay: 0.2114819933675356
      heading_lead: 0.38816717339305357
      lateral_gain: 0.5222046508948789
      jitter: 0.3
      brake_judgement: 0.6395397609339581
      feedback_gain: 0.1538060498696119
      compliance: 1.3172581486062096
      steering_gain: 1.2477552289852507
      torso_wn_max: 4.370761119749065
      decel: 0.5238422570320442
      preview: 0.8807421020511367
      yaw_damping: 0.9330733048658444
      sc_room_fraction: 0.811134604757809
    cost_on_three_courses: 196.8203496601381
    start: centre of each declared range
    iterations: 6
    Ci:
      predicted: 2.6374999999999997
      low: -0.09989380548311244
      high: 5.3748938054831115
      paper: 2.5
      paper_se: 0.5
      within_2se: true
    Tc:
      predicted: 31.91798640489578
      low: 28.533459507539103
      high: 35.302513302252464
      paper: 23.3
      paper_se: 2.8
      within_2se: false
provenance:
  command: pure-jax calibrate --calibration docs/calibration_runs/4_sc_room_fraction_start.yaml --iterations 1 --loco-iterations
    1 --out /work/diag/sct/fit1.yaml
  commit: 5871d56
  started_from: docs/calibration_runs/4_sc_room_fraction_start.yaml
  date: 2026-12-25 12:43 UTC
  machine: AMD EPYC; 2 cores; JAX 0.10.2
  seconds: 1764.9
  trials: 128000
  populations: 4
  riders_per_population: 20
  trials_per_rider_course_mode: 1
  population_seeds: 7000000+p
  iterations: 1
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
    - 0.8
    cost: 232.42294684808854
    trial_costs:
    - 2575.5360331119678
    - 633.716289652872
    - 300.0234856710535
    - 231.47183540163186
    accepted: true
  - iteration: 1
    theta:
    - 0.7377235529317978
    - 0.6513356851893053
    - 0.14615802133362177
    - 0.7928252999649971
    - 0.17833626978369746
    - 0.4561279242758915
    - 0.679339600744548
    - 0.3
    - 1.2995857991017996
    - 0.1
    - -0.964540718061285
    - 0.9496808619904581
    - 3.5256314673613733
    - 0.4330093716144884
    - 0.8936516517501886
    - 0.9542660263957478
    - 0.7936956447160818
    cost: 231.47183540163186
  leave_one_course_out_iterations: 1
  covariance: 'sandwich: the paper''s SEs and the draw of simulated riders (a bootstrap over riders, 400 draws), with a uniform
    prior over each range'
  method: Levenberg-Marquardt, forward-difference Jacobian under common random numbers
residuals:
  Tc no_sc: 2.3055746293067942
  Tc sc: 2.51967798975798
  Tc STW: 2.9063572327295923
  Tc STN: 2.001710994823559
  Tc ZZW: 2.21947721198753
  Tc ZZN: 2.489908461059843
  Ct no_sc: 6.75
  Ct sc: 1.8125000000000002
  Ct STW: 4.5
  Ct STN: 5.562499999999999
  Ct ZZW: 0.6874999999999998
  Ct ZZN: 5.374999999999999
  Cm no_sc: -3.4687499999999996
  Cm sc: -1.0
  Cm STW: -0.625
  Cm STN: -5.499999999999999
  Cm ZZW: -0.5000000000000001
  Cm ZZN: -0.8124999999999999
  Ci no_sc: -0.9140625000000002
  Ci sc: -0.5937499999999996
  Ci STW: 1.2812500000000004
  Ci STN: -2.984375
  Ci ZZW: -0.4062500000000002
  Ci ZZN: -0.09999999999999964
  halving STW: 0.0
  halving STN: 0.0
  halving ZZW: 0.0
  halving ZZN: 0.0
  groups Tc no_sc: -0.7196992039680481
  groups Tc sc: -0.6229332616695994
  groups Ci no_sc: -1.8515624999999998
  groups Ci sc: 2.34375
  weave sc: 0.7098627734339681
  tc change: 0.0
  unfinished no_sc: 0.0
  unfinished sc: 0.0
target: the paper's Table II and text findings
