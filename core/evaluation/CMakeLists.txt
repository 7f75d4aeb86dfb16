# magcal_evaluation: heading-correction baselines, held-out metrics (paper's Table 1), the pipeline
# that turns an AHRS + reference recording into aligned heading data, and the method comparison.
add_library(magcal_evaluation STATIC fourier_correction.cpp heading_metrics.cpp heading_data.cpp
                                     heading_csv.cpp heading_comparison.cpp method_choice.cpp
                                     live_heading.cpp family_bar.cpp
                                     training_coverage.cpp)
target_link_libraries(magcal_evaluation PUBLIC magcal_common magcal_heading magcal_neural magcal_io
                                               magcal_simulation
                                               nlohmann_json::nlohmann_json)
