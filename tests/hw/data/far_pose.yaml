# A person seated 0.9 m further out than the reference: beyond the Panda's reach.
hand: [1.40, 0.29, 0.35]
wrist: [1.40, 0.20, 0.35]
elbow: [1.40, -0.06, 0.35]
shoulder: [1.40, -0.36, 0.40]
