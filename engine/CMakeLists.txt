# Engine core: model, state, step, avoidance, metrics, rng. Kernels and Eigen only.
add_library(mrcov_engine STATIC avoidance.cc model.cc run.cc state.cc step.cc validate.cc)
target_include_directories(mrcov_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrcov_engine PUBLIC mrcov_kernels)

# I/O layer: the only user of nlohmann_json.
add_library(mrcov_io STATIC io/files.cc io/json_reader.cc io/run_json.cc io/scenario_json.cc
                            io/trace_csv.cc)
target_link_libraries(mrcov_io PUBLIC mrcov_engine nlohmann_json::nlohmann_json)

add_executable(mrcov cli/main.cc cli/arguments.cc cli/command_run.cc)
target_link_libraries(mrcov PRIVATE mrcov_io)

# Figures (SVG), drawn from runs and sweeps; engine core only, no JSON.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plot/CMakeLists.txt)
  add_subdirectory(plot)
endif()
