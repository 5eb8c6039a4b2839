# pure-jax tuned parameters · group mwcu · es · seed 0
# test set, against the node's defaults on the same trials (2000 trials, 125 riders): Ci -27.1 [-36.8, -15.2] %, Tc -6.9 [-7.4, -6.5] % (95 % intervals)
# pure-jax 0.1.0, 2026-12-24T18:23:58+00:00; report mwcu_report.md, provenance mwcu.json
eta: 4.2792
zeta: 0.3337
epsilon: 0.98
FB_coef: 0.1389
LR_coef: 1.2579
