---
# Revolve2's blokky_v1 (revolve2-standards 1.2.4, revolve2/standards/modular_robots_v1.py:213),
# generated with Revolve's modules (sizes and masses): see SOURCES.md.
# 15 modules: 5 active hinges, 9 bricks.
id: blokky_v1
body:
  id: Core  # revolve2: core_v1
  type: Core
  params: {red: 1.0, green: 0.1961, blue: 0.1961}
  children:
    0:  # revolve2 back
      id: Brick1  # revolve2: core_v1.back
      type: FixedBrick
      params: {red: 0.1961, green: 0.1961, blue: 1.0}
      orientation: 0
      children:
        1:  # revolve2 front
          id: Hinge3  # revolve2: core_v1.back.front
          type: ActiveHinge
          params: {red: 1.0, green: 1.0, blue: 1.0}
          orientation: 90
          children:
            1:  # revolve2 attachment
              id: Hinge4  # revolve2: core_v1.back.front.attachment
              type: ActiveHinge
              params: {red: 1.0, green: 1.0, blue: 1.0}
              orientation: -90
              children:
                1:  # revolve2 attachment
                  id: Brick2  # revolve2: core_v1.back.front.attachment.attachment
                  type: FixedBrick
                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                  orientation: 0
                  children:
                    1:  # revolve2 front
                      id: Brick3  # revolve2: core_v1.back.front.attachment.attachment.front
                      type: FixedBrick
                      params: {red: 0.1961, green: 0.1961, blue: 1.0}
                      orientation: 0
                      children:
                        2:  # revolve2 right
                          id: Brick4  # revolve2: core_v1.back.front.attachment.attachment.front.right
                          type: FixedBrick
                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                          orientation: 0
                          children:
                            1:  # revolve2 front
                              id: Brick6  # revolve2: core_v1.back.front.attachment.attachment.front.right.front
                              type: FixedBrick
                              params: {red: 0.1961, green: 0.1961, blue: 1.0}
                              orientation: 0
                            3:  # revolve2 left
                              id: Brick5  # revolve2: core_v1.back.front.attachment.attachment.front.right.left
                              type: FixedBrick
                              params: {red: 0.1961, green: 0.1961, blue: 1.0}
                              orientation: 0
                    2:  # revolve2 right
                      id: Brick7  # revolve2: core_v1.back.front.attachment.attachment.right
                      type: FixedBrick
                      params: {red: 0.1961, green: 0.1961, blue: 1.0}
                      orientation: 0
                      children:
                        1:  # revolve2 front
                          id: Brick8  # revolve2: core_v1.back.front.attachment.attachment.right.front
                          type: FixedBrick
                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                          orientation: 0
                          children:
                            1:  # revolve2 front
                              id: Hinge5  # revolve2: core_v1.back.front.attachment.attachment.right.front.front
                              type: ActiveHinge
                              params: {red: 1.0, green: 1.0, blue: 1.0}
                              orientation: 0
                            2:  # revolve2 right
                              id: Brick9  # revolve2: core_v1.back.front.attachment.attachment.right.front.right
                              type: FixedBrick
                              params: {red: 0.1961, green: 0.1961, blue: 1.0}
                              orientation: 0
        2:  # revolve2 right
          id: Hinge2  # revolve2: core_v1.back.right
          type: ActiveHinge
          params: {red: 1.0, green: 1.0, blue: 1.0}
          orientation: 90
    3:  # revolve2 left
      id: Hinge1  # revolve2: core_v1.left
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 90
brain:
  type: cpg
  learner:
    type: none
  controller:
    reset_neuron_random: false
    use_frame_of_reference: false
    init_neuron_state: 0.707
    range_ub: 1.0
    signal_factor_all: 4.0
    signal_factor_mid: 2.5
    signal_factor_left_right: 2.5
    abs_output_bound: 1.0
    # 6 weights (hinges, then coupled pairs; see SOURCES.md), uniform [0, 1]:
    # numpy default_rng([crc32('blokky'), 5]), the best of 64 seeds (SOURCES.md)
    weights: [0.579337, 0.031515, 0.792546, 0.302517, 0.000591, 0.034085]
