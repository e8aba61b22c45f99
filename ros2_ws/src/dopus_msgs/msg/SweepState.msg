# State of the robot's sweep along the skin.
uint8 STATE_IDLE=0
uint8 STATE_MOVING=1
uint8 STATE_PAUSED=2
uint8 STATE_DONE=3
uint8 STATE_STOPPED=4            # safety stop (force limit, e-stop, watchdog)
uint8 MODE_IMPEDANCE=0
uint8 MODE_POSITION=1
std_msgs/Header header
uint8 state
string state_name
uint8 control_mode
uint32 sweep_id
float32 progress                 # 0..1 along the path
float32 distance_mm              # travelled along the path
float32 length_mm
float32 tilt_deg                 # current out-of-plane angle relative to the nominal orientation
float32 trajectory_tilt_deg      # tilt the rest of the path is driven with
string reason
