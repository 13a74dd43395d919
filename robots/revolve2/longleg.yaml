---
# Revolve2's longleg_v1 (revolve2-standards 1.2.4, revolve2/standards/modular_robots_v1.py:396),
# generated with Revolve's modules (sizes and masses): see SOURCES.md.
# 15 modules: 12 active hinges, 2 bricks.
id: longleg_v1
body:
  id: Core  # revolve2: core_v1
  type: Core
  params: {red: 1.0, green: 0.1961, blue: 0.1961}
  children:
    3:  # revolve2 left
      id: Hinge1  # revolve2: core_v1.left
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 90
      children:
        1:  # revolve2 attachment
          id: Hinge2  # revolve2: core_v1.left.attachment
          type: ActiveHinge
          params: {red: 1.0, green: 1.0, blue: 1.0}
          orientation: 0
          children:
            1:  # revolve2 attachment
              id: Hinge3  # revolve2: core_v1.left.attachment.attachment
              type: ActiveHinge
              params: {red: 1.0, green: 1.0, blue: 1.0}
              orientation: 0
              children:
                1:  # revolve2 attachment
                  id: Hinge4  # revolve2: core_v1.left.attachment.attachment.attachment
                  type: ActiveHinge
                  params: {red: 1.0, green: 1.0, blue: 1.0}
                  orientation: -90
                  children:
                    1:  # revolve2 attachment
                      id: Hinge5  # revolve2: core_v1.left.attachment.attachment.attachment.attachment
                      type: ActiveHinge
                      params: {red: 1.0, green: 1.0, blue: 1.0}
                      orientation: 0
                      children:
                        1:  # revolve2 attachment
                          id: Brick1  # revolve2: core_v1.left.attachment.attachment.attachment.attachment.attachment
                          type: FixedBrick
                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                          orientation: 0
                          children:
                            1:  # revolve2 front
                              id: Hinge7  # revolve2: core_v1.left.attachment.attachment.attachment.attachment.attachment.front
                              type: ActiveHinge
                              params: {red: 1.0, green: 1.0, blue: 1.0}
                              orientation: 0
                            2:  # revolve2 right
                              id: Hinge6  # revolve2: core_v1.left.attachment.attachment.attachment.attachment.attachment.right
                              type: ActiveHinge
                              params: {red: 1.0, green: 1.0, blue: 1.0}
                              orientation: 0
                            3:  # revolve2 left
                              id: Hinge8  # revolve2: core_v1.left.attachment.attachment.attachment.attachment.attachment.left
                              type: ActiveHinge
                              params: {red: 1.0, green: 1.0, blue: 1.0}
                              orientation: 90
                              children:
                                1:  # revolve2 attachment
                                  id: Hinge9  # revolve2: core_v1.left.attachment.attachment.attachment.attachment.attachment.left.attachment
                                  type: ActiveHinge
                                  params: {red: 1.0, green: 1.0, blue: 1.0}
                                  orientation: -90
                                  children:
                                    1:  # revolve2 attachment
                                      id: Brick2  # revolve2: core_v1.left.attachment.attachment.attachment.attachment.attachment.left.attachment.attachment
                                      type: FixedBrick
                                      params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                      orientation: 0
                                      children:
                                        2:  # revolve2 right
                                          id: Hinge10  # revolve2: core_v1.left.attachment.attachment.attachment.attachment.attachment.left.attachment.attachment.right
                                          type: ActiveHinge
                                          params: {red: 1.0, green: 1.0, blue: 1.0}
                                          orientation: 90
                                        3:  # revolve2 left
                                          id: Hinge11  # revolve2: core_v1.left.attachment.attachment.attachment.attachment.attachment.left.attachment.attachment.left
                                          type: ActiveHinge
                                          params: {red: 1.0, green: 1.0, blue: 1.0}
                                          orientation: 90
                                          children:
                                            1:  # revolve2 attachment
                                              id: Hinge12  # revolve2: core_v1.left.attachment.attachment.attachment.attachment.attachment.left.attachment.attachment.left.attachment
                                              type: ActiveHinge
                                              params: {red: 1.0, green: 1.0, blue: 1.0}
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
    # 24 weights (hinges, then coupled pairs; see SOURCES.md), uniform [0, 1]:
    # numpy default_rng([crc32('longleg'), 18]), the best of 64 seeds (SOURCES.md)
    weights: [0.588684, 0.941734, 0.10142, 0.327124, 0.62081, 0.664513, 0.563793, 0.417559, 0.864294, 0.725806, 0.473993, 0.36778, 0.298182, 0.063723, 0.318334, 0.498243, 0.07751, 0.117545, 0.568399, 0.329791, 0.122397, 0.698412, 0.877854, 0.863293]
