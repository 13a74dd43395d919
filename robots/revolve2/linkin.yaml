---
# Revolve2's linkin_v1 (revolve2-standards 1.2.4, revolve2/standards/modular_robots_v1.py:365),
# generated with Revolve's modules (sizes and masses): see SOURCES.md.
# 15 modules: 12 active hinges, 2 bricks.
id: linkin_v1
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
                      id: Brick1  # revolve2: core_v1.right.attachment.attachment.attachment.attachment
                      type: FixedBrick
                      params: {red: 0.1961, green: 0.1961, blue: 1.0}
                      orientation: 0
                      children:
                        1:  # revolve2 front
                          id: Brick2  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.front
                          type: FixedBrick
                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                          orientation: 0
                        2:  # revolve2 right
                          id: Hinge8  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.right
                          type: ActiveHinge
                          params: {red: 1.0, green: 1.0, blue: 1.0}
                          orientation: 90
                          children:
                            1:  # revolve2 attachment
                              id: Hinge9  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.right.attachment
                              type: ActiveHinge
                              params: {red: 1.0, green: 1.0, blue: 1.0}
                              orientation: -90
                              children:
                                1:  # revolve2 attachment
                                  id: Hinge10  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.right.attachment.attachment
                                  type: ActiveHinge
                                  params: {red: 1.0, green: 1.0, blue: 1.0}
                                  orientation: 0
                                  children:
                                    1:  # revolve2 attachment
                                      id: Hinge11  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.right.attachment.attachment.attachment
                                      type: ActiveHinge
                                      params: {red: 1.0, green: 1.0, blue: 1.0}
                                      orientation: 90
                                      children:
                                        1:  # revolve2 attachment
                                          id: Hinge12  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.right.attachment.attachment.attachment.attachment
                                          type: ActiveHinge
                                          params: {red: 1.0, green: 1.0, blue: 1.0}
                                          orientation: 0
                        3:  # revolve2 left
                          id: Hinge6  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.left
                          type: ActiveHinge
                          params: {red: 1.0, green: 1.0, blue: 1.0}
                          orientation: 0
                          children:
                            1:  # revolve2 attachment
                              id: Hinge7  # revolve2: core_v1.right.attachment.attachment.attachment.attachment.left.attachment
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
    # 21 weights (hinges, then coupled pairs; see SOURCES.md), uniform [0, 1]:
    # numpy default_rng([crc32('linkin'), 34]), the best of 64 seeds (SOURCES.md)
    weights: [0.084887, 0.99117, 0.873534, 0.471373, 0.731946, 0.231805, 0.393808, 0.604127, 0.038346, 0.168454, 0.870108, 0.268706, 0.216962, 0.344395, 0.158482, 0.55104, 0.602295, 0.391297, 0.028174, 0.242901, 0.991421]
