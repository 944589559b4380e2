# culture_explain: a dialogue rendered as text a person can read, and as JSON; the transcript of a
# dialogue of the engine (of_dialogue.cpp).
add_library(culture_explain
  src/explain.cpp
  src/hypothesis.cpp
  src/json.cpp
  src/of_dialogue.cpp
  src/phrasing.cpp
  src/transcript.cpp
  src/values.cpp
)
target_include_directories(culture_explain PUBLIC include)
target_link_libraries(culture_explain PUBLIC culture_model culture_dialogue nlohmann_json::nlohmann_json
  PRIVATE culture_fmt culture_warnings)
