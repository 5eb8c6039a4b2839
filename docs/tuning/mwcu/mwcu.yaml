# pure-jax tuned parameters · group mwcu · grad · seed 0
# test set, against the node's defaults on the same trials (2000 trials, 125 riders): Ci +44.9 [+23.3, +74.8] %, Tc -12.6 [-12.9, -12.2] % (95 % intervals)
# pure-jax 0.1.0, 2026-12-24T21:35:04+00:00; report mwcu_report.md, provenance mwcu.json
eta: 2.9307
zeta: 0.6417
epsilon: 0.9158
FB_coef: 0.1085
LR_coef: 1.2375
