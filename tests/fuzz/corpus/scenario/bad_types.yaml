set: [1, 2]
defaults: {mode: sideways, time_limit_s: "soon"}
trials: {id: x}
