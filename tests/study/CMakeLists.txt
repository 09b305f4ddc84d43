# The analytic `command` model the study tests run campaigns with (built beside test_study).
add_executable(crater_analytic_model models/analytic_model.cpp)
target_link_libraries(crater_analytic_model PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(test_study PRIVATE CRATER_ANALYTIC_MODEL="$<TARGET_FILE:crater_analytic_model>")
add_dependencies(test_study crater_analytic_model)
