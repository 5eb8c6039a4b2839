format: pure-jax calibration 1
constants:
  preferred_speed:
    value: 0.74739
    lo: 0.4
    hi: 1.0
    unit: m/s
    reason: cruising speed of the average ABU on a clear straight; the study's riders took 20-34 s over 8-12 m courses with
      corners
    sd: 0.11215358086095935
    prior_sd: 0.17320508075688773
    identified: false
  reaction_delay:
    value: 0.174865
    lo: 0.1
    hi: 0.45
    unit: s
    reason: mean perception-to-intent delay of the average ABU; human choice reaction times lie in 0.15-0.4 s
    sd: 0.04365650737890109
    prior_sd: 0.10103629710818451
    identified: true
  brake_judgement:
    value: 1.3
    lo: 0.5
    hi: 1.3
    unit: ''
    reason: judged over true braking distance (< 1 brakes late)
    sd: 0.16316783411182412
    prior_sd: 0.23094010767585033
    identified: false
  steering_gain:
    value: 0.960622
    lo: 0.5
    hi: 1.6
    unit: ''
    reason: weight of the cross-track correction in the steering
    sd: 0.20387919549449265
    prior_sd: 0.3175426480542942
    identified: false
  preview:
    value: 0.875494
    lo: 0.4
    hi: 1.6
    unit: s
    reason: lookahead along the route per m/s of speed
    sd: 0.18790091777027823
    prior_sd: 0.3464101615137755
    identified: false
  jitter:
    value: 0.3
    lo: 0.3
    hi: 1.5
    unit: Nm
    reason: SD of the torso torque noise; a torque of several Nm moves a ballbot by 0.1 m/s, far beyond the straight lines
      riders held in 0.7 m paths
    sd: 0.10866703754978038
    prior_sd: 0.34641016151377546
    identified: true
  decel:
    value: 0.435171
    lo: 0.2
    hi: 0.8
    unit: m/s^2
    reason: deceleration a rider plans to brake with; a seated rider on a ballbot accepts well under 0.1 g
    sd: 0.11189228687726974
    prior_sd: 0.17320508075688776
    identified: false
  lat_accel:
    value: 0.630943
    lo: 0.15
    hi: 0.8
    unit: m/s^2
    reason: lateral acceleration a rider accepts in a turn
    sd: 0.10120699738714675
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
    value: 3.533446
    lo: 3.0
    hi: 6.0
    unit: rad/s
    reason: the fastest torso in the population; voluntary trunk movements stay below about 1 Hz (6 rad/s)
    sd: 0.23171980992500307
    prior_sd: 0.8660254037844387
    identified: true
  feedback_gain:
    value: 0.1
    lo: 0.1
    hi: 0.8
    unit: ''
    reason: extra lean per unit of (intended - actual) speed / max speed
    sd: 0.15644002910250449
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
    value: -1.145766
    lo: -1.5
    hi: 2.0
    unit: logit
    reason: 'logit of the average ABU''s compliance (0: fights the controller''s counter-lean, 1: yields to it)'
    sd: 0.8506830839072504
    prior_sd: 1.0103629710818451
    identified: false
  anticipation:
    value: 0.789271
    lo: 0.2
    hi: 1.2
    unit: s
    reason: how far beyond the reaction delay the rider predicts the robot's cross-track error; 0 s doubles collisions, beyond
      1 s riders overshoot
    sd: 0.0599726451279201
    prior_sd: 0.2886751345948129
    identified: true
  heading_lead:
    value: 0.448185
    lo: 0.1
    hi: 1.0
    unit: m
    reason: how far beyond the lookahead the rider's heading point lies
    sd: 0.11717692686572966
    prior_sd: 0.2598076211353316
    identified: true
  room_time:
    value: 0.146888
    lo: 0.04
    hi: 0.2
    unit: s
    reason: 'a spot with room x beside the robot is passed at x / room_time at most (0.05 m of room: 1.25 to 0.25 m/s)'
    sd: 0.014847052474720464
    prior_sd: 0.046188021535170064
    identified: true
  lateral_gain:
    value: 0.687905
    lo: 0.2
    hi: 1.2
    unit: 1/s
    reason: sideways correction per m of predicted cross-track error
    sd: 0.13769308859825571
    prior_sd: 0.2886751345948129
    identified: true
  yaw_damping:
    value: 1.006756
    lo: 0.2
    hi: 1.2
    unit: s
    reason: twist eased off per rad/s of yaw rate already under way
    sd: 0.13887183489940988
    prior_sd: 0.2886751345948129
    identified: true
  sc_room_fraction:
    value: 0.777466
    lo: 0.4
    hi: 1.0
    unit: ''
    reason: 'the share of their own room time a rider keeps with the node''s speed assistance on: riders leave part of the
      distance keeping to an assistance they trust (1: none); the study''s riders rode as fast with shared control as without
      it'
    sd: 0.11757454986634676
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
- - 0.012578425699935745
  - -0.0026947363902437094
  - -0.0004992453459926112
  - 0.00020132209992195968
  - 0.00025830259625566563
  - -0.00013006361622611794
  - 0.0020515471801242904
  - 0.0015695401155968935
  - -0.002855908140010992
  - -0.0007550082862813768
  - -0.0168101537922904
  - 0.004534999915400656
  - -0.013404217139996732
  - -0.0005408118570232111
  - -0.011250973005416269
  - 0.005462097206406388
  - 0.0013610603272931412
- - -0.0026947363902437094
  - 0.010242856320121929
  - 0.00024317123364670561
  - 0.0014103885688161958
  - -0.00044945529908678027
  - -0.0038174958493196573
  - 0.0030741130534859286
  - -0.002532870703710687
  - -0.0011761609424192675
  - -0.005464483936303992
  - 0.0002783779451326541
  - -0.004732526017243572
  - 0.001004073892492938
  - -0.00011294736644337287
  - 0.006195716136760959
  - -0.005456363032180904
  - 0.00025787269687917787
- - -0.0004992453459926112
  - 0.00024317123364670561
  - 0.00022043496718710307
  - 0.00037108744980495596
  - -0.00010184469255249216
  - 0.0006529947434161915
  - 5.725626151108817e-05
  - -6.120103162247128e-05
  - 0.00032136833408841713
  - -0.0005782883050552863
  - -0.001923041397794049
  - -0.0012080754117274354
  - 0.0008379087931650203
  - 8.457515815828836e-06
  - -0.0005476467544814126
  - -0.0008225248751107494
  - -0.0009684525771789502
- - 0.00020132209992195968
  - 0.0014103885688161958
  - 0.00037108744980495596
  - 0.003596718163639439
  - -0.002016217155897633
  - 0.0003237282142045015
  - 0.005386005243893308
  - -0.0035866534048193763
  - -0.0002772443813192155
  - 0.0012549234531056752
  - -0.012901993210755436
  - -0.009363875980038825
  - -0.004517857114283496
  - 0.0020322115538613118
  - -0.0017904130300615386
  - -0.0034227269685216614
  - -0.0002838351693217053
- - 0.00025830259625566563
  - -0.00044945529908678027
  - -0.00010184469255249216
  - -0.002016217155897633
  - 0.001905890636524045
  - 0.00031429319214637075
  - -0.003841723210893465
  - 0.0021026545813095142
  - 0.00019263449269901056
  - -0.0012443162531437352
  - 0.0021924008225411226
  - 0.005194494356166918
  - 0.004478139155855329
  - -0.00205379282947335
  - 0.0008912981524200809
  - 0.001149980100783845
  - -0.00047856365091348977
- - -0.00013006361622611794
  - -0.0038174958493196573
  - 0.0006529947434161915
  - 0.0003237282142045015
  - 0.00031429319214637075
  - 0.013730432189696558
  - -0.008206896368432531
  - -0.004096296922785108
  - 0.0006303252001579687
  - -0.0008164187051782456
  - -0.022491123408598306
  - 0.0008204605937397813
  - 0.009980888073393857
  - -0.006034142433767687
  - -0.01257118064396075
  - 0.00022957896739024276
  - -0.0015022460098596613
- - 0.0020515471801242904
  - 0.0030741130534859286
  - 5.725626151108817e-05
  - 0.005386005243893308
  - -0.003841723210893465
  - -0.008206896368432531
  - 0.0189593866477271
  - -0.0037282015530413657
  - -0.00400065269070196
  - 0.0031784625160098537
  - -0.011128159157537485
  - -0.020745787047514178
  - -0.020749603855424167
  - 0.007640363344195735
  - 0.0002888556226141939
  - -5.881551648562162e-05
  - 0.00039379642657655584
- - 0.0015695401155968935
  - -0.002532870703710687
  - -6.120103162247128e-05
  - -0.0035866534048193763
  - 0.0021026545813095142
  - -0.004096296922785108
  - -0.0037282015530413657
  - 0.011808525049845378
  - -0.0001392499536380364
  - -0.005931962424238363
  - 0.014211723077625613
  - 0.009539687736411246
  - 0.003242856020272674
  - 0.00035785437245931773
  - 0.00045464206138496526
  - 0.0029711024943184124
  - -0.0024365158027398097
- - -0.002855908140010992
  - -0.0011761609424192675
  - 0.00032136833408841713
  - -0.0002772443813192155
  - 0.00019263449269901056
  - 0.0006303252001579687
  - -0.00400065269070196
  - -0.0001392499536380364
  - 0.026623742088743754
  - 0.004470260435921062
  - -0.0022120891243890754
  - 0.0054616610038172786
  - 0.004630523431585298
  - 0.008626684190648888
  - 0.006379104434109349
  - -0.0056020955545140645
  - -0.003173983869503303
- - -0.0007550082862813768
  - -0.005464483936303992
  - -0.0005782883050552863
  - 0.0012549234531056752
  - -0.0012443162531437352
  - -0.0008164187051782456
  - 0.0031784625160098537
  - -0.005931962424238363
  - 0.004470260435921062
  - 0.02447348270559245
  - -0.004880134439193716
  - 0.0004737825976937234
  - -0.010914347220592256
  - 0.002363568742247587
  - 0.007262963805471774
  - 0.0012788041115076518
  - 0.0013987401374888396
- - -0.0168101537922904
  - 0.0002783779451326541
  - -0.001923041397794049
  - -0.012901993210755436
  - 0.0021924008225411226
  - -0.022491123408598306
  - -0.011128159157537485
  - 0.014211723077625613
  - -0.0022120891243890754
  - -0.004880134439193716
  - 0.7236617092459501
  - 0.027806440072409087
  - 0.030531354974147166
  - -0.00014463489488626897
  - 0.024927589859303247
  - -0.0031518003395767905
  - -0.0067934364717806076
- - 0.004534999915400656
  - -0.004732526017243572
  - -0.0012080754117274354
  - -0.009363875980038825
  - 0.005194494356166918
  - 0.0008204605937397813
  - -0.020745787047514178
  - 0.009539687736411246
  - 0.0054616610038172786
  - 0.0004737825976937234
  - 0.027806440072409087
  - 0.04156672635548156
  - 0.003911683777207908
  - -0.004753928377551354
  - 0.0011328522591886405
  - 0.008574576782602117
  - 0.0009226572267407376
- - -0.013404217139996732
  - 0.001004073892492938
  - 0.0008379087931650203
  - -0.004517857114283496
  - 0.004478139155855329
  - 0.009980888073393857
  - -0.020749603855424167
  - 0.003242856020272674
  - 0.004630523431585298
  - -0.010914347220592256
  - 0.030531354974147166
  - 0.003911683777207908
  - 0.05369407031167955
  - -0.01085678442187236
  - 0.01113108224078916
  - -0.013442225222531705
  - -0.0014932890238986002
- - -0.0005408118570232111
  - -0.00011294736644337287
  - 8.457515815828836e-06
  - 0.0020322115538613118
  - -0.00205379282947335
  - -0.006034142433767687
  - 0.007640363344195735
  - 0.00035785437245931773
  - 0.008626684190648888
  - 0.002363568742247587
  - -0.00014463489488626897
  - -0.004753928377551354
  - -0.01085678442187236
  - 0.01251988386262523
  - 0.0033887166385166015
  - -0.0007951030997195546
  - -0.0025306805156466105
- - -0.011250973005416269
  - 0.006195716136760959
  - -0.0005476467544814126
  - -0.0017904130300615386
  - 0.0008912981524200809
  - -0.01257118064396075
  - 0.0002888556226141939
  - 0.00045464206138496526
  - 0.006379104434109349
  - 0.007262963805471774
  - 0.024927589859303247
  - 0.0011328522591886405
  - 0.01113108224078916
  - 0.0033887166385166015
  - 0.03530675489891286
  - -0.010923125494273048
  - 0.004245017773994992
- - 0.005462097206406388
  - -0.005456363032180904
  - -0.0008225248751107494
  - -0.0034227269685216614
  - 0.001149980100783845
  - 0.00022957896739024276
  - -5.881551648562162e-05
  - 0.0029711024943184124
  - -0.0056020955545140645
  - 0.0012788041115076518
  - -0.0031518003395767905
  - 0.008574576782602117
  - -0.013442225222531705
  - -0.0007951030997195546
  - -0.010923125494273048
  - 0.01928538652832896
  - 0.0007190488069496108
- - 0.0013610603272931412
  - 0.00025787269687917787
  - -0.0009684525771789502
  - -0.0002838351693217053
  - -0.00047856365091348977
  - -0.0015022460098596613
  - 0.00039379642657655584
  - -0.0024365158027398097
  - -0.003173983869503303
  - 0.0013987401374888396
  - -0.0067934364717806076
  - 0.0009226572267407376
  - -0.0014932890238986002
  - -0.0025306805156466105
  - 0.004245017773994992
  - 0.0007190488069496108
  - 0.01382377477627406
identified:
- room_time
- anticipation
- reaction_delay
- heading_lead
- lateral_gain
- jitter
- torso_wn_max
- yaw_damping
loose:
- preferred_speed
- lat_accel
- brake_judgement
- feedback_gain
- compliance
- steering_gain
- decel
- preview
- sc_room_fraction
cells:
- cell: Tc no_sc
  simulated: 31.8137757897377
  low: 31.185256614030557
  high: 32.442294965444844
  paper: 25.9
  paper_se: 2.5
  within_2se: false
- cell: Tc sc
  simulated: 32.80205592811107
  low: 32.17962608289651
  high: 33.424485773325635
  paper: 25.9
  paper_se: 2.6
  within_2se: false
- cell: Tc STW
  simulated: 30.87787296772003
  low: 30.196710348990724
  high: 31.559035586449337
  paper: 26.3
  paper_se: 1.5
  within_2se: false
- cell: Tc STN
  simulated: 42.02882145047188
  low: 41.374446071667506
  high: 42.683196829276255
  paper: 34.3
  paper_se: 3.7
  within_2se: false
- cell: Tc ZZW
  simulated: 25.707275927066803
  low: 25.211716326847668
  high: 26.202835527285938
  paper: 19.6
  paper_se: 2.7
  within_2se: false
- cell: Tc ZZN
  simulated: 30.617693090438845
  low: 29.897217061220328
  high: 31.338169119657362
  paper: 23.3
  paper_se: 2.8
  within_2se: false
- cell: Ct no_sc
  simulated: 1.2593750000000001
  low: 1.0734601775955586
  high: 1.4452898224044417
  paper: 0.7
  paper_se: 0.1
  within_2se: false
- cell: Ct sc
  simulated: 0.46875
  low: 0.3423555171726151
  high: 0.5951444828273849
  paper: 0.3
  paper_se: 0.1
  within_2se: true
- cell: Ct STW
  simulated: 0.528125
  low: 0.3943255013856458
  high: 0.6619244986143541
  paper: 0.2
  paper_se: 0.1
  within_2se: false
- cell: Ct STN
  simulated: 1.41875
  low: 1.0759104259653411
  high: 1.7615895740346588
  paper: 1.1
  paper_se: 0.1
  within_2se: false
- cell: Ct ZZW
  simulated: 0.290625
  low: 0.20632601810306997
  high: 0.3749239818969301
  paper: 0.2
  paper_se: 0.1
  within_2se: true
- cell: Ct ZZN
  simulated: 1.21875
  low: 1.0520129978789163
  high: 1.3854870021210837
  paper: 0.6
  paper_se: 0.1
  within_2se: false
- cell: Cm no_sc
  simulated: 0.209375
  low: 0.1658372202645223
  high: 0.2529127797354777
  paper: 0.6
  paper_se: 0.1
  within_2se: false
- cell: Cm sc
  simulated: 0.09687499999999999
  low: -0.003632396944624597
  high: 0.19738239694462456
  paper: 0.2
  paper_se: 0.1
  within_2se: true
- cell: Cm STW
  simulated: 0.049999999999999996
  low: 0.00130325501005292
  high: 0.09869674498994707
  paper: 0.1
  paper_se: 0.0
  within_2se: false
- cell: Cm STN
  simulated: 0.059375
  low: -0.0146776839430844
  high: 0.1334276839430844
  paper: 0.6
  paper_se: 0.1
  within_2se: false
- cell: Cm ZZW
  simulated: 0.103125
  low: 0.021458075939629506
  high: 0.18479192406037048
  paper: 0.2
  paper_se: 0.1
  within_2se: true
- cell: Cm ZZN
  simulated: 0.4
  low: 0.3250572907349547
  high: 0.47494270926504534
  paper: 0.6
  paper_se: 0.2
  within_2se: true
- cell: Ci no_sc
  simulated: 1.8875000000000002
  low: 1.6532915434282502
  high: 2.12170845657175
  paper: 2.5
  paper_se: 0.4
  within_2se: true
- cell: Ci sc
  simulated: 0.7593749999999999
  low: 0.3578987777688647
  high: 1.1608512222311351
  paper: 0.9
  paper_se: 0.2
  within_2se: true
- cell: Ci STW
  simulated: 0.678125
  low: 0.4726010815021245
  high: 0.8836489184978755
  paper: 0.6
  paper_se: 0.2
  within_2se: true
- cell: Ci STN
  simulated: 1.5968749999999998
  low: 1.0832834888176415
  high: 2.1104665111823584
  paper: 3.0
  paper_se: 0.4
  within_2se: false
- cell: Ci ZZW
  simulated: 0.6
  low: 0.32794890449332575
  high: 0.8720510955066743
  paper: 0.8
  paper_se: 0.2
  within_2se: true
- cell: Ci ZZN
  simulated: 2.4187499999999997
  low: 2.1768734459140124
  high: 2.660626554085987
  paper: 2.5
  paper_se: 0.5
  within_2se: true
findings:
  sc_halves_ci_every_course: 4
  tc_change_within_10pct: 8
  narrow_scores_higher_ci: 8
  no_sc_ci_in_study_range: 8
leave_one_course_out:
  STW:
    theta:
      preferred_speed: 0.7880276444780732
      lat_accel: 0.45060276832381696
      room_time: 0.12498350202640464
      anticipation: 0.6188674843595896
      reaction_delay: 0.15944865362330826
      heading_lead: 0.3433747700435092
      lateral_gain: 0.7682031695203031
      jitter: 0.3
      brake_judgement: 0.9986807305653096
      feedback_gain: 0.5104924964304665
      compliance: 1.6370579956677185
      steering_gain: 0.7762802697192844
      torso_wn_max: 4.470428501845514
      decel: 0.7409083548518937
      preview: 0.5961821741508327
      yaw_damping: 0.6388955667210979
      sc_room_fraction: 0.8042461580205603
    cost_on_three_courses: 209.15994247602998
    start: centre of each declared range
    iterations: 7
    Ci:
      predicted: 5.268750000000001
      low: -3.4257358212572164
      high: 13.963235821257218
      paper: 0.6
      paper_se: 0.2
      within_2se: false
    Tc:
      predicted: 32.10356710553169
      low: 27.476230430455292
      high: 36.73090378060809
      paper: 26.3
      paper_se: 1.5
      within_2se: false
  STN:
    theta:
      preferred_speed: 0.6869015673666309
      lat_accel: 0.4480715136821379
      room_time: 0.15574581961266376
      anticipation: 0.7062931992208537
      reaction_delay: 0.15820722053227845
      heading_lead: 0.5078914157945319
      lateral_gain: 0.6041410950556471
      jitter: 0.3
      brake_judgement: 1.2385136880957273
      feedback_gain: 0.19024465932043505
      compliance: -0.9070911442751597
      steering_gain: 1.0064236637602837
      torso_wn_max: 4.152418931944526
      decel: 0.5594500889935343
      preview: 0.7995669032204935
      yaw_damping: 0.995534881564911
      sc_room_fraction: 0.4
    cost_on_three_courses: 71.80869164277433
    start: centre of each declared range
    iterations: 7
    Ci:
      predicted: 2.153125
      low: -0.8154028830929172
      high: 5.121652883092917
      paper: 3.0
      paper_se: 0.4
      within_2se: false
    Tc:
      predicted: 40.01597172021866
      low: 34.58681745258823
      high: 45.44512598784909
      paper: 34.3
      paper_se: 3.7
      within_2se: true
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
    cost_on_three_courses: 405.8847540671718
    start: centre of each declared range
    iterations: 7
    Ci:
      predicted: 0.8125
      low: -0.3151248034649494
      high: 1.9401248034649494
      paper: 0.8
      paper_se: 0.2
      within_2se: true
    Tc:
      predicted: 27.814650177955627
      low: 25.749762454582427
      high: 29.879537901328828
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
    cost_on_three_courses: 173.5180626312605
    start: centre of each declared range
    iterations: 7
    Ci:
      predicted: 2.6125000000000003
      low: 0.6618320069973194
      high: 4.563167993002681
      paper: 2.5
      paper_se: 0.5
      within_2se: true
    Tc:
      predicted: 31.99062440991402
      low: 27.93282051297337
      high: 36.04842830685467
      paper: 23.3
      paper_se: 2.8
      within_2se: false
provenance:
  command: pure-jax calibrate --calibration docs/calibration_runs/5_sc_room_fraction.yaml --populations 8 --iterations 2 --loco-iterations
    1 --out /work/diag/sct/fit2.yaml
  commit: 5871d56
  started_from: docs/calibration_runs/5_sc_room_fraction.yaml
  date: 2026-12-25 14:02 UTC
  machine: AMD EPYC; 2 cores; JAX 0.10.2
  seconds: 4410.4
  trials: 284160
  populations: 8
  riders_per_population: 20
  trials_per_rider_course_mode: 1
  population_seeds: 7000000+p
  iterations: 2
  fd_step: 0.08
  history:
  - iteration: 0
    theta:
    - 0.737724
    - 0.651336
    - 0.146158
    - 0.792825
    - 0.178336
    - 0.456128
    - 0.67934
    - 0.3
    - 1.299586
    - 0.1
    - -0.964541
    - 0.949681
    - 3.525631
    - 0.433009
    - 0.893652
    - 0.954266
    - 0.793696
    cost: 229.0012206303213
    trial_costs:
    - 8308.818185305605
    - 989.3240239854138
    - 262.39793413584965
    - 209.11280051339844
    accepted: true
  - iteration: 1
    theta:
    - 0.7552059703372066
    - 0.6443610515753256
    - 0.146922638859135
    - 0.7912529555362062
    - 0.17828247932621022
    - 0.45244220170454413
    - 0.6852862769669319
    - 0.3
    - 1.3
    - 0.1
    - -1.1003121469414243
    - 0.9578734256776505
    - 3.5309070017525914
    - 0.4420092425550624
    - 0.8881984465283715
    - 1.0094635243114904
    - 0.8022372187024934
    cost: 209.11280051339844
    trial_costs:
    - 1910.8607468135674
    - 616.7448781916783
    - 282.52474639146516
    - 206.26325858153322
    accepted: true
  - iteration: 2
    theta:
    - 0.7473902793618984
    - 0.6309427987568446
    - 0.14688762008754477
    - 0.7892708824998979
    - 0.17486464003925806
    - 0.4481853584790213
    - 0.6879048608022837
    - 0.3
    - 1.3
    - 0.1
    - -1.145766076349769
    - 0.9606215126240564
    - 3.5334458125596346
    - 0.43517056348581123
    - 0.8754941025439332
    - 1.006756148271909
    - 0.7774658995375485
    cost: 206.26325858153322
  leave_one_course_out_iterations: 1
  covariance: 'sandwich: the paper''s SEs and the draw of simulated riders (a bootstrap over riders, 400 draws), with a uniform
    prior over each range'
  method: Levenberg-Marquardt, forward-difference Jacobian under common random numbers
residuals:
  Tc no_sc: 2.3655103158950808
  Tc sc: 2.6546368954273363
  Tc STW: 3.051915311813353
  Tc STN: 2.088870662289698
  Tc ZZW: 2.2619540470617783
  Tc ZZN: 2.613461818013873
  Ct no_sc: 5.593750000000002
  Ct sc: 1.6875
  Ct STW: 3.281249999999999
  Ct STN: 3.1874999999999987
  Ct ZZW: 0.9062500000000001
  Ct ZZN: 6.1875
  Cm no_sc: -3.90625
  Cm sc: -1.0312500000000002
  Cm STW: -1.0000000000000002
  Cm STN: -5.40625
  Cm ZZW: -0.9687500000000001
  Cm ZZN: -0.9999999999999998
  Ci no_sc: -1.5312499999999996
  Ci sc: -0.7031250000000006
  Ci STW: 0.390625
  Ci STN: -3.5078125000000004
  Ci ZZW: -1.0000000000000002
  Ci ZZN: -0.16250000000000053
  halving STW: 0.0
  halving STN: 0.0
  halving ZZW: 1.7355371900826433
  halving ZZN: 0.0
  groups Tc no_sc: -0.6887430644035326
  groups Tc sc: -0.6723033476334355
  groups Ci no_sc: -1.2812499999999998
  groups Ci sc: 1.75
  weave sc: 0.6097151702252852
  tc change: 0.0
  unfinished no_sc: 0.0
  unfinished sc: 0.0
target: the paper's Table II and text findings
