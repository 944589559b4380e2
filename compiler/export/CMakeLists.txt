# culture_export: writers for the expanded framework (i23, apx, dot, json, tgf, GraphML,
# node-link JSON, dump --af text).
add_library(culture_export
  src/write_iccma.cpp
  src/write_dot.cpp
  src/write_json.cpp
  src/write_af.cpp
  src/write_interchange.cpp
)
target_include_directories(culture_export PUBLIC include)
target_link_libraries(culture_export PUBLIC culture_model PRIVATE culture_base nlohmann_json::nlohmann_json
  culture_fmt culture_warnings)
