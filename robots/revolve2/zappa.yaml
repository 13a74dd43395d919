---
# Revolve2's zappa_v1 (revolve2-standards 1.2.4, revolve2/standards/modular_robots_v1.py:723),
# generated with Revolve's modules (sizes and masses): see SOURCES.md.
# 15 modules: 11 active hinges, 3 bricks.
id: zappa_v1
body:
  id: Core  # revolve2: core_v1
  type: Core
  params: {red: 1.0, green: 0.1961, blue: 0.1961}
  children:
    0:  # revolve2 back
      id: Hinge1  # revolve2: core_v1.back
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 0
    2:  # revolve2 right
      id: Hinge2  # revolve2: core_v1.right
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 90
      children:
        1:  # revolve2 attachment
          id: Hinge3  # revolve2: core_v1.right.attachment
          type: ActiveHinge
          params: {red: 1.0, green: 1.0, blue: 1.0}
          orientation: 0
          children:
            1:  # revolve2 attachment
              id: Hinge4  # revolve2: core_v1.right.attachment.attachment
              type: ActiveHinge
              params: {red: 1.0, green: 1.0, blue: 1.0}
              orientation: 0
              children:
                1:  # revolve2 attachment
                  id: Hinge5  # revolve2: core_v1.right.attachment.attachment.attachment
                  type: ActiveHinge
                  params: {red: 1.0, green: 1.0, blue: 1.0}
                  orientation: -90
                  children:
                    1:  # revolve2 attachment
                      id: Hinge6  # revolve2: core_v1.right.attachment.attachment.attachment.attachment
                      type: ActiveHinge
                      params: {red: 1.0, green: 1.0, blue: 1.0}
                      orientation: 0
                      children:
                        1:  # revolve2 attachment
                          id: Brick1  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.attachment
                          type: FixedBrick
                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                          orientation: 0
                          children:
                            1:  # revolve2 front
                              id: Hinge7  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.attachment.front
                              type: ActiveHinge
                              params: {red: 1.0, green: 1.0, blue: 1.0}
                              orientation: 0
                              children:
                                1:  # revolve2 attachment
                                  id: Hinge8  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.attachment.front.attachment
                                  type: ActiveHinge
                                  params: {red: 1.0, green: 1.0, blue: 1.0}
                                  orientation: 0
                            3:  # revolve2 left
                              id: Hinge9  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.attachment.left
                              type: ActiveHinge
                              params: {red: 1.0, green: 1.0, blue: 1.0}
                              orientation: 90
                              children:
                                1:  # revolve2 attachment
                                  id: Brick2  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.attachment.left.attachment
                                  type: FixedBrick
                                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                  orientation: -90
                                  children:
                                    1:  # revolve2 front
                                      id: Hinge11  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.attachment.left.attachment.front
                                      type: ActiveHinge
                                      params: {red: 1.0, green: 1.0, blue: 1.0}
                                      orientation: 0
                                    3:  # revolve2 left
                                      id: Hinge10  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.attachment.left.attachment.left
                                      type: ActiveHinge
                                      params: {red: 1.0, green: 1.0, blue: 1.0}
                                      orientation: 0
                                      children:
                                        1:  # revolve2 attachment
                                          id: Brick3  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.attachment.left.attachment.left.attachment
                                          type: FixedBrick
                                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                          orientation: 0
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
    # 22 weights (hinges, then coupled pairs; see SOURCES.md), uniform [0, 1]:
    # numpy default_rng([crc32('zappa'), 28]), the best of 64 seeds (SOURCES.md)
    weights: [0.932757, 0.794076, 0.977563, 0.347597, 0.21215, 0.117631, 0.572319, 0.86869, 0.145874, 0.797947, 0.918339, 0.160417, 0.024659, 0.075516, 0.051692, 0.164551, 0.303431, 0.07712, 0.555151, 0.525567, 0.127739, 0.133113]
