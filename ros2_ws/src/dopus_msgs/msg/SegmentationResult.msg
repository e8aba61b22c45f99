# Output of the stateful segmenter for one duplex frame; header copied from the DuplexFrame.
std_msgs/Header header
sensor_msgs/Image mask           # mono8, 255 = vessel, same stamp/frame_id as the input
string model_name
float32 inference_ms             # model forward only
float32 processing_ms            # message in -> mask out inside the node
float32 vessel_fraction          # fraction of mask pixels that are vessel
uint32 frames_dropped            # frames skipped so far because the node fell behind
uint32 sweep_id
