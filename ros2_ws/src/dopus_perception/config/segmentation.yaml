# segmentation node (dopus_perception.nodes.segmentation): every key is a ROS parameter declared from the config dataclass(es)
# (dopus_common.ros.declare_config); ranges and descriptions live there.
segmentation:
  ros__parameters:
    # SegmentationNodeConfig
    checkpoint: ""  # checkpoint file (empty: the package's weights/dopusnet4.pt)
    device: auto  # where the model runs
    backend: auto  # inference backend (auto: fastest that builds)
    num_threads: 1  # CPU inference threads, torch's and OpenVINO's (0: torch default, one per core); 1 leaves the other cores to the graph and waits on no OpenMP team (docs/perception/README.md)
    frame_width: 320  # width of the duplex frames (the HSV split's output); 0 = the model's input
    frame_height: 320  # height of the duplex frames; 0 = the model's input
