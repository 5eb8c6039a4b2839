# pure-jax tuned parameters · group all · es · seed 0
# test set, against the node's defaults on the same trials (2000 trials, 125 riders): Ci +72.5 [+32.0, +133.9] %, Tc -14.7 [-15.2, -14.3] % (95 % intervals)
# pure-jax 0.1.0, 2026-12-24T20:56:56+00:00; report all_report.md, provenance all.json
eta: 0.906
zeta: 0.5781
epsilon: 0.9696
FB_coef: 0.047
LR_coef: 1.2018
