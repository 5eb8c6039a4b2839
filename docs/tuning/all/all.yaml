# pure-jax tuned parameters · group all · es · seed 0
# test set, against the node's defaults on the same trials (2000 trials, 125 riders): Ci +15.4 [-3.7, +42.1] %, Tc -8.9 [-9.3, -8.4] % (95 % intervals)
# pure-jax 0.1.0, 2026-12-24T18:00:01+00:00; report all_report.md, provenance all.json
eta: 1.1827
zeta: 0.7883
epsilon: 0.847
FB_coef: 0.0174
LR_coef: 0.4379
