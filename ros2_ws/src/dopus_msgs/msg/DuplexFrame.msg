# One duplex frame at network resolution, split from a scanner screen.
# header.stamp is the screen frame's stamp (copied through the whole pipeline).
std_msgs/Header header
sensor_msgs/Image bmode          # mono8, B-mode pane resized to network resolution
sensor_msgs/Image doppler        # mono8, grey-scale Doppler (HSV V of coloured pixels, 0 elsewhere)
builtin_interfaces/Time screen_stamp
geometry_msgs/PoseStamped probe_pose   # image-frame pose at acquisition (zero-stamped if unknown)
float32 mm_per_px_x              # pixel spacing of the network-resolution images
float32 mm_per_px_y
uint32 sweep_id
