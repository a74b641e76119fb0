set: &s anchors
defaults: &d {mode: human}
trials:
  - &t {id: a, seed: 1}
  - *t
  - <<: *d
    id: b
