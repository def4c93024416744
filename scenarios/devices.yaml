# Axis maps for `teleopsim drive --devices scenarios/devices.yaml` (docs/drive.md, "Axis maps").
# One entry per device; the first whose `match` is contained in SDL's joystick name
# (case-insensitive) or equals its GUID wins. A device no entry matches gets the built-in map:
# a game controller SDL knows (left stick X steers, right trigger throttle, left trigger brake)
# or any other joystick (axis 0 steers, axis 1 up = throttle, down = brake).
# Raw axes are SDL's int16 values, -32768..32767. Steer maps to [-1, 1] with + = left after
# `invert` (SDL reports X positive to the right, so real devices invert); a pedal maps
# `released` -> 0 and `pressed` -> 1, linear between, clamped. `teleopsim drive` prints each
# connected device's name and GUID, and its raw axes go to inputs.csv: move one control at a time
# to find its axis number and its two end values.
devices:
  # A Logitech G29-like wheel with pedals (SDL: "Logitech G29 Driving Force Racing Wheel"):
  # wheel on axis 0, pedals 32767 at rest to -32768 fully pressed (throttle 2, brake 3; the
  # clutch, axis 1, is not used).
  - match: "G29"
    steer: {axis: 0, invert: true}
    throttle: {axis: 2, released: 32767, pressed: -32768}
    brake: {axis: 3, released: 32767, pressed: -32768}

  # An Xbox or PlayStation pad read through SDL's game controller mapping (`axes: controller`:
  # numbers are SDL_GameControllerAxis: 0 left X, 1 left Y, 2 right X, 3 right Y, 4 left trigger,
  # 5 right trigger; triggers 0 released .. 32767 pressed). This is the built-in controller map
  # with the pedals on the right stick's Y instead (up = throttle, down = brake); delete the
  # entry to get the triggers back.
  - match: "Xbox"
    axes: controller
    steer: {axis: 0, invert: true}
    throttle: {axis: 3, released: 0, pressed: -32768}
    brake: {axis: 3, released: 0, pressed: 32767}
  - match: "PS4 Controller"
    axes: controller
    steer: {axis: 0, invert: true}
    throttle: {axis: 5, released: 0, pressed: 32767}
    brake: {axis: 4, released: 0, pressed: 32767}
