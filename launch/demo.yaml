# Two processes that talk: ./dopus launch launch/demo.yaml  (Ctrl-C ends both)
use_sim_time: false
nodes:
  - module: dopus_common.nodes.demo_talker
    parameters: {rate_hz: 2.0}
  - module: dopus_common.nodes.demo_listener
