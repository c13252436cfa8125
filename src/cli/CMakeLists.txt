# The command-line tool, built as build/surecover.
add_executable(surecover main.cpp huge_pages.cpp plan_command.cpp import_command.cpp map_options.cpp batch_command.cpp batch_figures.cpp validate_command.cpp render_command.cpp report_command.cpp animate_command.cpp batch_animations.cpp version_command.cpp)
target_link_libraries(surecover PRIVATE surecover_batch surecover_render surecover_animation surecover_reports surecover_validate surecover_io CLI11::CLI11)
surecover_common_options(surecover)
set_target_properties(surecover PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
