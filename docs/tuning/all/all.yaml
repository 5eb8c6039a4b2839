# pure-jax tuned parameters · group all · defaults · seed 0
# test set, against the node's defaults on the same trials (2000 trials, 125 riders): Ci +0.0 [+0.0, +0.0] %, Tc +0.0 [+0.0, +0.0] % (95 % intervals)
# pure-jax 0.1.0, 2026-12-25T14:42:30+00:00; report all_report.md, provenance all.json
eta: 5.0
zeta: 1.0
epsilon: 0.96
FB_coef: 0.25
LR_coef: 1.0
