# rad's NLU pipeline, written the way Rasa's config.yml is. The components are rad's own
# implementations: LinearIntentClassifier and LinearEntityExtractor stand where Rasa would put
# DIETClassifier.
recipe: default.v1
language: en
pipeline:
  - name: WhitespaceTokenizer
  - name: CountVectorsFeaturizer   # word unigrams and bigrams
    analyzer: word
    min_ngram: 1
    max_ngram: 2
  - name: CountVectorsFeaturizer   # character n-grams within word boundaries
    analyzer: char_wb
    min_ngram: 1
    max_ngram: 4
  - name: LinearIntentClassifier   # softmax regression trained by SGD at load
    epochs: 40
    learning_rate: 0.5
    learning_rate_decay: 0.1
    l2: 0.0001
  - name: OutOfScopeClassifier     # the out_of_scope examples against the rest: small talk
    threshold: 0.6                 # P(out of scope) from which a message is out_of_scope
    epochs: 20
  - name: FallbackClassifier       # below 0.3, or top two within 0.1: nlu_fallback
    threshold: 0.3
    ambiguity_threshold: 0.1
  - name: LinearEntityExtractor    # averaged-perceptron tagger learnt from [text](entity)
    epochs: 10
  - name: EntitySynonymMapper      # synonym: entries and annotated values
# No RegexEntityExtractor: the body_part lookup is a feature of the tagger only, since matching
# it alone would read "it's in your hand" (the gripper) as a body part.
# The dressing dialogue's policy is fixed in rad::dialogue::DialogueManager.
policies: []
