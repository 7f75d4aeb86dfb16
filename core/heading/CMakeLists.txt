# magcal_heading: heading maths, frame conversions, the attitude EKF, the robust attitude filter
# and time alignment of two streams.
add_library(magcal_heading STATIC angles.cpp frames.cpp attitude_ekf.cpp time_alignment.cpp
            butterworth_lowpass.cpp attitude_steps.cpp rest_detector.cpp gyro_bias_estimator.cpp
            magnetic_disturbance.cpp forward_speed_estimator.cpp robust_attitude_filter.cpp robust_attitude_offline.cpp
            complementary_tilt.cpp robust_attitude_tilt.cpp velocity_aided_tilt.cpp
            field_refinement.cpp)
target_link_libraries(magcal_heading PUBLIC magcal_common)
