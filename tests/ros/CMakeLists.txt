# ros/ (issue 12): every ROS test starts its own master on a free port (ros_master.hpp).
strata_add_test_suite(ros
  SOURCES
    conversions_test.cpp
  DEPS strata::ros
)
