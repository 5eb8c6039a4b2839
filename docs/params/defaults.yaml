# The node's live defaults (onboard.md)
eta: 5.0
zeta: 1.0
epsilon: 0.96
FB_coef: 0.25
LR_coef: 1.0
