demo_talker:
  ros__parameters:
    rate_hz: 5.0
    topic: /demo/chatter
