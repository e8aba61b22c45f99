cmake_minimum_required(VERSION 3.16)
project(dopus_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(std_msgs REQUIRED)
find_package(sensor_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/DuplexFrame.msg"
  "msg/SegmentationResult.msg"
  "msg/DopplerTrack.msg"
  "msg/DopplerTracks.msg"
  "msg/QualityStatus.msg"
  "msg/ReidState.msg"
  "msg/SweepState.msg"
  "srv/StartSweep.srv"
  "action/FanMotion.action"
  DEPENDENCIES builtin_interfaces std_msgs sensor_msgs geometry_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
