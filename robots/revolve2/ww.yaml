---
# Revolve2's ww_v1 (revolve2-standards 1.2.4, revolve2/standards/modular_robots_v1.py:693),
# generated with Revolve's modules (sizes and masses): see SOURCES.md.
# 15 modules: 10 active hinges, 4 bricks.
id: ww_v1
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
              orientation: -90
              children:
                1:  # revolve2 attachment
                  id: Brick1  # revolve2: core_v1.right.attachment.attachment.attachment
                  type: FixedBrick
                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                  orientation: 0
                  children:
                    3:  # revolve2 left
                      id: Hinge5  # revolve2: core_v1.right.attachment.attachment.attachment.left
                      type: ActiveHinge
                      params: {red: 1.0, green: 1.0, blue: 1.0}
                      orientation: 0
                      children:
                        1:  # revolve2 attachment
                          id: Brick2  # revolve2: core_v1.right.attachment.attachment.attachment.left.attachment
                          type: FixedBrick
                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                          orientation: 0
                          children:
                            1:  # revolve2 front
                              id: Brick3  # revolve2: core_v1.right.attachment.attachment.attachment.left.attachment.front
                              type: FixedBrick
                              params: {red: 0.1961, green: 0.1961, blue: 1.0}
                              orientation: 0
                              children:
                                2:  # revolve2 right
                                  id: Hinge7  # revolve2: core_v1.right.attachment.attachment.attachment.left.attachment.front.right
                                  type: ActiveHinge
                                  params: {red: 1.0, green: 1.0, blue: 1.0}
                                  orientation: 90
                                  children:
                                    1:  # revolve2 attachment
                                      id: Brick4  # revolve2: core_v1.right.attachment.attachment.attachment.left.attachment.front.right.attachment
                                      type: FixedBrick
                                      params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                      orientation: -90
                                      children:
                                        3:  # revolve2 left
                                          id: Hinge8  # revolve2: core_v1.right.attachment.attachment.attachment.left.attachment.front.right.attachment.left
                                          type: ActiveHinge
                                          params: {red: 1.0, green: 1.0, blue: 1.0}
                                          orientation: 90
                                          children:
                                            1:  # revolve2 attachment
                                              id: Hinge9  # revolve2: core_v1.right.attachment.attachment.attachment.left.attachment.front.right.attachment.left.attachment
                                              type: ActiveHinge
                                              params: {red: 1.0, green: 1.0, blue: 1.0}
                                              orientation: 0
                                              children:
                                                1:  # revolve2 attachment
                                                  id: Hinge10  # revolve2: core_v1.right.attachment.attachment.attachment.left.attachment.front.right.attachment.left.attachment.attachment
                                                  type: ActiveHinge
                                                  params: {red: 1.0, green: 1.0, blue: 1.0}
                                                  orientation: -90
                            3:  # revolve2 left
                              id: Hinge6  # revolve2: core_v1.right.attachment.attachment.attachment.left.attachment.left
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
    # 17 weights (hinges, then coupled pairs; see SOURCES.md), uniform [0, 1]:
    # numpy default_rng([crc32('ww'), 34]), the best of 64 seeds (SOURCES.md)
    weights: [0.01812, 0.65444, 0.864626, 0.819619, 0.047038, 0.193929, 0.800053, 0.053744, 0.502662, 0.661464, 0.277184, 0.060198, 0.343441, 0.286629, 0.603032, 0.534993, 0.167259]
