recipe: default.v1
language: en
pipeline:
  - name: WhitespaceTokenizer
  - name: CountVectorsFeaturizer
    analyzer: char_wb
    min_ngram: 5
    max_ngram: 1
  - name: LinearIntentClassifier
    epochs: -3
  - name: FallbackClassifier
    threshold: 1.5
