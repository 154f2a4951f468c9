add_library(jcf_plan STATIC frame_planner.cpp hull_reach.cpp surface_constants.cpp post_effects.cpp
                     depth_format.cpp)
target_include_directories(jcf_plan PUBLIC ${PROJECT_SOURCE_DIR}/compiler)
target_link_libraries(jcf_plan PUBLIC jcf_model jcf_variants jcf_effects)
jcf_project_warnings(jcf_plan)
