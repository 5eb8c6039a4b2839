# pure-jax tuned parameters · group all · es · seed 0
# test set, against the node's defaults on the same trials (2000 trials, 125 riders): Ci +24.5 [-21.8, +109.8] %, Tc -9.3 [-9.6, -9.0] % (95 % intervals)
# pure-jax 0.1.0, 2026-12-25T11:49:12+00:00; report all_report.md, provenance all.json
eta: 2.537
zeta: 0.5767
epsilon: 0.9859
FB_coef: 0.1475
LR_coef: 1.0137
