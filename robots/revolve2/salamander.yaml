---
# Revolve2's salamander_v1 (revolve2-standards 1.2.4, revolve2/standards/modular_robots_v1.py:157),
# generated with Revolve's modules (sizes and masses): see SOURCES.md.
# 25 modules: 14 active hinges, 10 bricks.
id: salamander_v1
body:
  id: Core  # revolve2: core_v1
  type: Core
  params: {red: 1.0, green: 0.1961, blue: 0.1961}
  children:
    0:  # revolve2 back
      id: Hinge4  # revolve2: core_v1.back
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 90
      children:
        1:  # revolve2 attachment
          id: Brick1  # revolve2: core_v1.back.attachment
          type: FixedBrick
          params: {red: 0.1961, green: 0.1961, blue: 1.0}
          orientation: -90
          children:
            1:  # revolve2 front
              id: Brick2  # revolve2: core_v1.back.attachment.front
              type: FixedBrick
              params: {red: 0.1961, green: 0.1961, blue: 1.0}
              orientation: 0
              children:
                1:  # revolve2 front
                  id: Hinge7  # revolve2: core_v1.back.attachment.front.front
                  type: ActiveHinge
                  params: {red: 1.0, green: 1.0, blue: 1.0}
                  orientation: 90
                  children:
                    1:  # revolve2 attachment
                      id: Brick3  # revolve2: core_v1.back.attachment.front.front.attachment
                      type: FixedBrick
                      params: {red: 0.1961, green: 0.1961, blue: 1.0}
                      orientation: -90
                      children:
                        1:  # revolve2 front
                          id: Brick6  # revolve2: core_v1.back.attachment.front.front.attachment.front
                          type: FixedBrick
                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                          orientation: 0
                          children:
                            1:  # revolve2 front
                              id: Brick7  # revolve2: core_v1.back.attachment.front.front.attachment.front.front
                              type: FixedBrick
                              params: {red: 0.1961, green: 0.1961, blue: 1.0}
                              orientation: 0
                              children:
                                1:  # revolve2 front
                                  id: Brick8  # revolve2: core_v1.back.attachment.front.front.attachment.front.front.front
                                  type: FixedBrick
                                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                  orientation: 0
                                  children:
                                    1:  # revolve2 front
                                      id: Hinge13  # revolve2: core_v1.back.attachment.front.front.attachment.front.front.front.front
                                      type: ActiveHinge
                                      params: {red: 1.0, green: 1.0, blue: 1.0}
                                      orientation: 90
                                      children:
                                        1:  # revolve2 attachment
                                          id: Brick9  # revolve2: core_v1.back.attachment.front.front.attachment.front.front.front.front.attachment
                                          type: FixedBrick
                                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                          orientation: -90
                                          children:
                                            1:  # revolve2 front
                                              id: Hinge14  # revolve2: core_v1.back.attachment.front.front.attachment.front.front.front.front.attachment.front
                                              type: ActiveHinge
                                              params: {red: 1.0, green: 1.0, blue: 1.0}
                                              orientation: 90
                                            3:  # revolve2 left
                                              id: Brick10  # revolve2: core_v1.back.attachment.front.front.attachment.front.front.front.front.attachment.left
                                              type: FixedBrick
                                              params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                              orientation: 0
                                3:  # revolve2 left
                                  id: Hinge12  # revolve2: core_v1.back.attachment.front.front.attachment.front.front.left
                                  type: ActiveHinge
                                  params: {red: 1.0, green: 1.0, blue: 1.0}
                                  orientation: 0
                            3:  # revolve2 left
                              id: Hinge11  # revolve2: core_v1.back.attachment.front.front.attachment.front.left
                              type: ActiveHinge
                              params: {red: 1.0, green: 1.0, blue: 1.0}
                              orientation: 0
                        3:  # revolve2 left
                          id: Hinge8  # revolve2: core_v1.back.attachment.front.front.attachment.left
                          type: ActiveHinge
                          params: {red: 1.0, green: 1.0, blue: 1.0}
                          orientation: 0
                          children:
                            1:  # revolve2 attachment
                              id: Brick4  # revolve2: core_v1.back.attachment.front.front.attachment.left.attachment
                              type: FixedBrick
                              params: {red: 0.1961, green: 0.1961, blue: 1.0}
                              orientation: 0
                              children:
                                1:  # revolve2 front
                                  id: Hinge9  # revolve2: core_v1.back.attachment.front.front.attachment.left.attachment.front
                                  type: ActiveHinge
                                  params: {red: 1.0, green: 1.0, blue: 1.0}
                                  orientation: 90
                                  children:
                                    1:  # revolve2 attachment
                                      id: Hinge10  # revolve2: core_v1.back.attachment.front.front.attachment.left.attachment.front.attachment
                                      type: ActiveHinge
                                      params: {red: 1.0, green: 1.0, blue: 1.0}
                                      orientation: -90
                                3:  # revolve2 left
                                  id: Brick5  # revolve2: core_v1.back.attachment.front.front.attachment.left.attachment.left
                                  type: FixedBrick
                                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                  orientation: 0
                3:  # revolve2 left
                  id: Hinge6  # revolve2: core_v1.back.attachment.front.left
                  type: ActiveHinge
                  params: {red: 1.0, green: 1.0, blue: 1.0}
                  orientation: 0
            3:  # revolve2 left
              id: Hinge5  # revolve2: core_v1.back.attachment.left
              type: ActiveHinge
              params: {red: 1.0, green: 1.0, blue: 1.0}
              orientation: 0
    2:  # revolve2 right
      id: Hinge3  # revolve2: core_v1.right
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 0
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
          orientation: -90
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
    # 25 weights (hinges, then coupled pairs; see SOURCES.md), uniform [0, 1]:
    # numpy default_rng([crc32('salamander'), 34]), the best of 64 seeds (SOURCES.md)
    weights: [0.857274, 0.552136, 0.248478, 0.385242, 0.722054, 0.397276, 0.481731, 0.33113, 0.360914, 0.953442, 0.018822, 0.325703, 0.525275, 0.826112, 0.025835, 0.990545, 0.510359, 0.020909, 0.154776, 0.792722, 0.263745, 0.618356, 0.078781, 0.810563, 0.174526]
