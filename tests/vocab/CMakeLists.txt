kecra_add_test(vocab_test SOURCES task_test.cpp pose_vocab_test.cpp answer_test.cpp LIBS kecra_vocab LABELS vocab)
