demo_listener:
  ros__parameters:
    topic: /demo/chatter
