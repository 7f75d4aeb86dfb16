# magcal_heading: heading maths, frame conversions, the attitude EKF and time alignment of two streams.
add_library(magcal_heading STATIC angles.cpp frames.cpp attitude_ekf.cpp time_alignment.cpp
                                  complementary_tilt.cpp)
target_link_libraries(magcal_heading PUBLIC magcal_common)
