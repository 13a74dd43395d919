---
# Revolve2's pentapod_v1 (revolve2-standards 1.2.4, revolve2/standards/modular_robots_v1.py:472),
# generated with Revolve's modules (sizes and masses): see SOURCES.md.
# 15 modules: 10 active hinges, 4 bricks.
id: pentapod_v1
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
          orientation: 0
          children:
            1:  # revolve2 attachment
              id: Hinge3  # revolve2: core_v1.right.attachment.attachment
              type: ActiveHinge
              params: {red: 1.0, green: 1.0, blue: 1.0}
              orientation: 0
              children:
                1:  # revolve2 attachment
                  id: Hinge4  # revolve2: core_v1.right.attachment.attachment.attachment
                  type: ActiveHinge
                  params: {red: 1.0, green: 1.0, blue: 1.0}
                  orientation: -90
                  children:
                    1:  # revolve2 attachment
                      id: Brick1  # revolve2: core_v1.right.attachment.attachment.attachment.attachment
                      type: FixedBrick
                      params: {red: 0.1961, green: 0.1961, blue: 1.0}
                      orientation: 0
                      children:
                        1:  # revolve2 front
                          id: Hinge6  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.front
                          type: ActiveHinge
                          params: {red: 1.0, green: 1.0, blue: 1.0}
                          orientation: 90
                          children:
                            1:  # revolve2 attachment
                              id: Brick2  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.front.attachment
                              type: FixedBrick
                              params: {red: 0.1961, green: 0.1961, blue: 1.0}
                              orientation: -90
                              children:
                                1:  # revolve2 front
                                  id: Hinge8  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.front.attachment.front
                                  type: ActiveHinge
                                  params: {red: 1.0, green: 1.0, blue: 1.0}
                                  orientation: 90
                                  children:
                                    1:  # revolve2 attachment
                                      id: Brick4  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.front.attachment.front.attachment
                                      type: FixedBrick
                                      params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                      orientation: -90
                                      children:
                                        2:  # revolve2 right
                                          id: Hinge10  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.front.attachment.front.attachment.right
                                          type: ActiveHinge
                                          params: {red: 1.0, green: 1.0, blue: 1.0}
                                          orientation: 0
                                        3:  # revolve2 left
                                          id: Hinge9  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.front.attachment.front.attachment.left
                                          type: ActiveHinge
                                          params: {red: 1.0, green: 1.0, blue: 1.0}
                                          orientation: 0
                                2:  # revolve2 right
                                  id: Hinge7  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.front.attachment.right
                                  type: ActiveHinge
                                  params: {red: 1.0, green: 1.0, blue: 1.0}
                                  orientation: 0
                                3:  # revolve2 left
                                  id: Brick3  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.front.attachment.left
                                  type: FixedBrick
                                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                  orientation: 0
                        3:  # revolve2 left
                          id: Hinge5  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.left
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
    # 22 weights (hinges, then coupled pairs; see SOURCES.md), uniform [0, 1]:
    # numpy default_rng([crc32('pentapod'), 53]), the best of 64 seeds (SOURCES.md)
    weights: [0.438972, 0.198847, 0.673612, 0.090227, 0.458601, 0.098069, 0.836397, 0.324483, 0.978877, 0.921249, 0.05806, 0.637254, 0.38867, 0.203983, 0.945871, 0.107042, 0.339951, 0.91902, 0.572656, 0.253675, 0.915161, 0.642011]
