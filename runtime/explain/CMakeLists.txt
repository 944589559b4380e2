# culture_explain: a dialogue rendered as text a person can read, and as JSON.
add_library(culture_explain
  src/explain.cpp
  src/hypothesis.cpp
  src/json.cpp
  src/phrasing.cpp
  src/transcript.cpp
  src/values.cpp
)
target_include_directories(culture_explain PUBLIC include)
target_link_libraries(culture_explain PUBLIC culture_model nlohmann_json::nlohmann_json
  PRIVATE culture_fmt culture_warnings)
