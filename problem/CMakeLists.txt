stride_library(problem
  src/collocation_nlp.cpp
  src/config.cpp
  src/config_keys.cpp
  src/key_table.cpp
  src/near_miss.cpp
  src/least_squares_objective.cpp
  src/fd_check.cpp
  src/multibody.cpp
  src/transcription.cpp
)
target_link_libraries(stride_problem PUBLIC stride::ad)
