---
# Revolve2's insect_v1 (revolve2-standards 1.2.4, revolve2/standards/modular_robots_v1.py:336),
# generated with Revolve's modules (sizes and masses): see SOURCES.md.
# 12 modules: 9 active hinges, 2 bricks.
id: insect_v1
body:
  id: Core  # revolve2: core_v1
  type: Core
  params: {red: 1.0, green: 0.1961, blue: 0.1961}
  children:
    2:  # revolve2 right
      id: Hinge1  # revolve2: core_v1.right
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 90
      children:
        1:  # revolve2 attachment
          id: Hinge2  # revolve2: core_v1.right.attachment
          type: ActiveHinge
          params: {red: 1.0, green: 1.0, blue: 1.0}
          orientation: -90
          children:
            1:  # revolve2 attachment
              id: Brick1  # revolve2: core_v1.right.attachment.attachment
              type: FixedBrick
              params: {red: 0.1961, green: 0.1961, blue: 1.0}
              orientation: 0
              children:
                1:  # revolve2 front
                  id: Hinge4  # revolve2: core_v1.right.attachment.attachment.front
                  type: ActiveHinge
                  params: {red: 1.0, green: 1.0, blue: 1.0}
                  orientation: 90
                2:  # revolve2 right
                  id: Hinge3  # revolve2: core_v1.right.attachment.attachment.right
                  type: ActiveHinge
                  params: {red: 1.0, green: 1.0, blue: 1.0}
                  orientation: 0
                3:  # revolve2 left
                  id: Hinge5  # revolve2: core_v1.right.attachment.attachment.left
                  type: ActiveHinge
                  params: {red: 1.0, green: 1.0, blue: 1.0}
                  orientation: 90
                  children:
                    1:  # revolve2 attachment
                      id: Brick2  # revolve2: core_v1.right.attachment.attachment.left.attachment
                      type: FixedBrick
                      params: {red: 0.1961, green: 0.1961, blue: 1.0}
                      orientation: -90
                      children:
                        1:  # revolve2 front
                          id: Hinge6  # revolve2: core_v1.right.attachment.attachment.left.attachment.front
                          type: ActiveHinge
                          params: {red: 1.0, green: 1.0, blue: 1.0}
                          orientation: 90
                        2:  # revolve2 right
                          id: Hinge7  # revolve2: core_v1.right.attachment.attachment.left.attachment.right
                          type: ActiveHinge
                          params: {red: 1.0, green: 1.0, blue: 1.0}
                          orientation: 0
                          children:
                            1:  # revolve2 attachment
                              id: Hinge8  # revolve2: core_v1.right.attachment.attachment.left.attachment.right.attachment
                              type: ActiveHinge
                              params: {red: 1.0, green: 1.0, blue: 1.0}
                              orientation: 0
                              children:
                                1:  # revolve2 attachment
                                  id: Hinge9  # revolve2: core_v1.right.attachment.attachment.left.attachment.right.attachment.attachment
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
    # 20 weights (hinges, then coupled pairs; see SOURCES.md), uniform [0, 1]:
    # numpy default_rng([crc32('insect'), 32]), the best of 64 seeds (SOURCES.md)
    weights: [0.131094, 0.193373, 0.008881, 0.825083, 0.923446, 0.443166, 0.054938, 0.581795, 0.086927, 0.975517, 0.056401, 0.051689, 0.645823, 0.975744, 0.248573, 0.421844, 0.451102, 0.184538, 0.587742, 0.936962]
