# Segmentation-quality decision for one frame (paper Sec. IV-C).
uint8 REASON_OK=0
uint8 REASON_NO_VALID_TRACK=1
uint8 REASON_TRACKS_OUTSIDE_MASK=2
uint8 REASON_NO_MASK=3
std_msgs/Header header           # stamp of the screen frame the decision is about
bool good
uint8 reason_code
string reason
uint32 tracks_total
uint32 tracks_valid
uint32 tracks_inside_mask
