# pure-jax tuned parameters · group abu · grad · seed 0
# test set, against the node's defaults on the same trials (2000 trials, 125 riders): Ci +8.3 [-30.4, +81.4] %, Tc -12.8 [-13.1, -12.5] % (95 % intervals)
# pure-jax 0.1.0, 2026-12-24T21:13:42+00:00; report abu_report.md, provenance abu.json
eta: 3.0756
zeta: 0.4617
epsilon: 0.9305
FB_coef: 0.1169
LR_coef: 0.9997
