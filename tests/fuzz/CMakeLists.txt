set_property(DIRECTORY APPEND PROPERTY LABELS fuzz)
hexpen_test(test_fuzz_corpus
  SOURCES corpus_test.cpp
  LIBS hexpen_fuzz_targets
  LABEL sanitize)
