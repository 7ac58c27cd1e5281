{fluid: {type: MIL-PRF-83282, air_content: [1, 2]}, servovalve: ~}
