# The operator contract at the human checkpoints (reviews and answers). The agent depends on it;
# the operators implement it.
add_library(kecra_dialogue STATIC review.cpp)
target_link_libraries(kecra_dialogue PUBLIC kecra_motion kecra_sim kecra_vocab PRIVATE kecra_options)
