# The run configuration: RunConfig read from YAML and --set, written back, its key reference.
find_package(yaml-cpp REQUIRED CONFIG)
find_package(nlohmann_json 3.2 REQUIRED CONFIG)
find_package(tinyxml2 REQUIRED CONFIG)
stride_library(config
  src/config_reference.cpp
  src/config_yaml.cpp
  src/ensemble.cpp
  src/file_keys.cpp
  src/key_yaml.cpp
  src/mjcf.cpp
  src/run_config.cpp
  src/run_keys.cpp
)
target_link_libraries(stride_config PUBLIC stride::mpc yaml-cpp
                      PRIVATE nlohmann_json::nlohmann_json tinyxml2::tinyxml2)
