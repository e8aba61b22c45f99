# One tracked Doppler blob (minimum enclosing circle of a Doppler contour).
uint32 id
geometry_msgs/Point centre_px    # x, y in network-resolution pixels (z = 0)
geometry_msgs/Point centre_mm    # x lateral, y depth in mm (z = 0)
float32 radius_px
float32 radius_mm
bool is_copy                     # the latest entry is a copy of the previous centre (no blob matched)
bool valid                       # >= min_new_fraction of the last `window` entries are new
float32 new_fraction
