# Re-identification state machine state and the counters of the paper's Table V.
uint8 STATE_IDLE=0
uint8 STATE_SWEEPING=1
uint8 STATE_SEARCHING=2
uint8 STATE_RETURNING=3
uint8 STATE_BLOCKED=4
uint8 STATE_DONE=5
std_msgs/Header header
uint8 state
string state_name
float32 original_angle_deg       # orientation offsets relative to the sweep's nominal orientation
float32 trajectory_angle_deg
float32 commanded_angle_deg
uint32 occurrences
uint32 successes
uint32 failures
uint32 steps_total
float32 steps_mean
float32 success_rate
string last_reason
