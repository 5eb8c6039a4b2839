# pure-jax tuned parameters · group abu · grad · seed 0
# test set, against the node's defaults on the same trials (2000 trials, 125 riders): Ci -35.4 [-49.3, -17.5] %, Tc -8.1 [-8.5, -7.6] % (95 % intervals)
# pure-jax 0.1.0, 2026-12-24T18:11:41+00:00; report abu_report.md, provenance abu.json
eta: 3.3741
zeta: 0.4455
epsilon: 0.9142
FB_coef: 0.1265
LR_coef: 0.6319
