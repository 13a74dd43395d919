---
# Revolve2's tinlicker_v1 (revolve2-standards 1.2.4, revolve2/standards/modular_robots_v1.py:631),
# generated with Revolve's modules (sizes and masses): see SOURCES.md.
# 15 modules: 8 active hinges, 6 bricks.
id: tinlicker_v1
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
                        3:  # revolve2 left
                          id: Brick2  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.left
                          type: FixedBrick
                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                          orientation: 0
                          children:
                            1:  # revolve2 front
                              id: Hinge5  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.left.front
                              type: ActiveHinge
                              params: {red: 1.0, green: 1.0, blue: 1.0}
                              orientation: 90
                            2:  # revolve2 right
                              id: Brick3  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.left.right
                              type: FixedBrick
                              params: {red: 0.1961, green: 0.1961, blue: 1.0}
                              orientation: 0
                              children:
                                1:  # revolve2 front
                                  id: Hinge6  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.left.right.front
                                  type: ActiveHinge
                                  params: {red: 1.0, green: 1.0, blue: 1.0}
                                  orientation: 0
                                  children:
                                    1:  # revolve2 attachment
                                      id: Brick5  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.left.right.front.attachment
                                      type: FixedBrick
                                      params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                      orientation: 0
                                      children:
                                        1:  # revolve2 front
                                          id: Hinge7  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.left.right.front.attachment.front
                                          type: ActiveHinge
                                          params: {red: 1.0, green: 1.0, blue: 1.0}
                                          orientation: 90
                                        2:  # revolve2 right
                                          id: Brick6  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.left.right.front.attachment.right
                                          type: FixedBrick
                                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                          orientation: 0
                                          children:
                                            2:  # revolve2 right
                                              id: Hinge8  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.left.right.front.attachment.right.right
                                              type: ActiveHinge
                                              params: {red: 1.0, green: 1.0, blue: 1.0}
                                              orientation: 90
                                3:  # revolve2 left
                                  id: Brick4  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.left.right.left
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
    # 11 weights (hinges, then coupled pairs; see SOURCES.md), uniform [0, 1]:
    # numpy default_rng([crc32('tinlicker'), 57]), the best of 64 seeds (SOURCES.md)
    weights: [0.453558, 0.438062, 0.136285, 0.801858, 0.006288, 0.620463, 0.139979, 0.303816, 0.584858, 0.02948, 0.335096]
