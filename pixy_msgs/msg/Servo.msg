# A Pixy servo command (pixy_node subscribes to it when use_servos is true).
uint8 channel
uint16 position
