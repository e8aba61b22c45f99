std_msgs/Header header           # stamp of the duplex frame the tracks were updated with
DopplerTrack[] tracks
