---
# Revolve2's squarish_v1 (revolve2-standards 1.2.4, revolve2/standards/modular_robots_v1.py:528),
# generated with Revolve's modules (sizes and masses): see SOURCES.md.
# 13 modules: 6 active hinges, 6 bricks.
id: squarish_v1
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
      children:
        1:  # revolve2 attachment
          id: Brick1  # revolve2: core_v1.back.attachment
          type: FixedBrick
          params: {red: 0.1961, green: 0.1961, blue: 1.0}
          orientation: 0
          children:
            1:  # revolve2 front
              id: Hinge2  # revolve2: core_v1.back.attachment.front
              type: ActiveHinge
              params: {red: 1.0, green: 1.0, blue: 1.0}
              orientation: 0
            3:  # revolve2 left
              id: Hinge3  # revolve2: core_v1.back.attachment.left
              type: ActiveHinge
              params: {red: 1.0, green: 1.0, blue: 1.0}
              orientation: 90
              children:
                1:  # revolve2 attachment
                  id: Brick2  # revolve2: core_v1.back.attachment.left.attachment
                  type: FixedBrick
                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                  orientation: -90
                  children:
                    3:  # revolve2 left
                      id: Brick3  # revolve2: core_v1.back.attachment.left.attachment.left
                      type: FixedBrick
                      params: {red: 0.1961, green: 0.1961, blue: 1.0}
                      orientation: 0
                      children:
                        1:  # revolve2 front
                          id: Hinge5  # revolve2: core_v1.back.attachment.left.attachment.left.front
                          type: ActiveHinge
                          params: {red: 1.0, green: 1.0, blue: 1.0}
                          orientation: 0
                        2:  # revolve2 right
                          id: Hinge6  # revolve2: core_v1.back.attachment.left.attachment.left.right
                          type: ActiveHinge
                          params: {red: 1.0, green: 1.0, blue: 1.0}
                          orientation: 90
                          children:
                            1:  # revolve2 attachment
                              id: Brick4  # revolve2: core_v1.back.attachment.left.attachment.left.right.attachment
                              type: FixedBrick
                              params: {red: 0.1961, green: 0.1961, blue: 1.0}
                              orientation: -90
                              children:
                                3:  # revolve2 left
                                  id: Brick5  # revolve2: core_v1.back.attachment.left.attachment.left.right.attachment.left
                                  type: FixedBrick
                                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                  orientation: 0
                                  children:
                                    3:  # revolve2 left
                                      id: Brick6  # revolve2: core_v1.back.attachment.left.attachment.left.right.attachment.left.left
                                      type: FixedBrick
                                      params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                      orientation: 0
                        3:  # revolve2 left
                          id: Hinge4  # revolve2: core_v1.back.attachment.left.attachment.left.left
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
    # 12 weights (hinges, then coupled pairs; see SOURCES.md), uniform [0, 1]:
    # numpy default_rng([crc32('squarish'), 29]), the best of 64 seeds (SOURCES.md)
    weights: [0.174654, 0.135102, 0.098495, 0.861564, 0.215815, 0.850169, 0.36567, 0.468071, 0.025176, 0.139013, 0.690113, 0.632421]
