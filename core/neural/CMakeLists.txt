# magcal_neural: the BP network (multilayer perceptron in Eigen), its trainers and the heading model.
add_library(magcal_neural STATIC mlp.cpp trainer.cpp time_split.cpp heading_model.cpp)
target_link_libraries(magcal_neural PUBLIC magcal_common magcal_heading nlohmann_json::nlohmann_json)
