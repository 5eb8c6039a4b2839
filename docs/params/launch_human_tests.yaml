# The values the robot's launch file notes for human tests (facts.md; not active there): eta 5.0, zeta 2.5, epsilon 0.8
eta: 5.0
zeta: 2.5
epsilon: 0.8
