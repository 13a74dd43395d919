---
# Revolve2's snake_v1 (revolve2-standards 1.2.4, revolve2/standards/modular_robots_v1.py:554),
# generated with Revolve's modules (sizes and masses): see SOURCES.md.
# 16 modules: 8 active hinges, 7 bricks.
id: snake_v1
body:
  id: Core  # revolve2: core_v1
  type: Core
  params: {red: 1.0, green: 0.1961, blue: 0.1961}
  children:
    3:  # revolve2 left
      id: Hinge1  # revolve2: core_v1.left
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 0
      children:
        1:  # revolve2 attachment
          id: Brick1  # revolve2: core_v1.left.attachment
          type: FixedBrick
          params: {red: 0.1961, green: 0.1961, blue: 1.0}
          orientation: 0
          children:
            1:  # revolve2 front
              id: Hinge2  # revolve2: core_v1.left.attachment.front
              type: ActiveHinge
              params: {red: 1.0, green: 1.0, blue: 1.0}
              orientation: 90
              children:
                1:  # revolve2 attachment
                  id: Brick2  # revolve2: core_v1.left.attachment.front.attachment
                  type: FixedBrick
                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                  orientation: -90
                  children:
                    1:  # revolve2 front
                      id: Hinge3  # revolve2: core_v1.left.attachment.front.attachment.front
                      type: ActiveHinge
                      params: {red: 1.0, green: 1.0, blue: 1.0}
                      orientation: 0
                      children:
                        1:  # revolve2 attachment
                          id: Brick3  # revolve2: core_v1.left.attachment.front.attachment.front.attachment
                          type: FixedBrick
                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                          orientation: 0
                          children:
                            1:  # revolve2 front
                              id: Hinge4  # revolve2: core_v1.left.attachment.front.attachment.front.attachment.front
                              type: ActiveHinge
                              params: {red: 1.0, green: 1.0, blue: 1.0}
                              orientation: 90
                              children:
                                1:  # revolve2 attachment
                                  id: Brick4  # revolve2: core_v1.left.attachment.front.attachment.front.attachment.front.attachment
                                  type: FixedBrick
                                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                  orientation: -90
                                  children:
                                    1:  # revolve2 front
                                      id: Hinge5  # revolve2: core_v1.left.attachment.front.attachment.front.attachment.front.attachment.front
                                      type: ActiveHinge
                                      params: {red: 1.0, green: 1.0, blue: 1.0}
                                      orientation: 0
                                      children:
                                        1:  # revolve2 attachment
                                          id: Brick5  # revolve2: core_v1.left.attachment.front.attachment.front.attachment.front.attachment.front.attachment
                                          type: FixedBrick
                                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                          orientation: 0
                                          children:
                                            1:  # revolve2 front
                                              id: Hinge6  # revolve2: core_v1.left.attachment.front.attachment.front.attachment.front.attachment.front.attachment.front
                                              type: ActiveHinge
                                              params: {red: 1.0, green: 1.0, blue: 1.0}
                                              orientation: 90
                                              children:
                                                1:  # revolve2 attachment
                                                  id: Brick6  # revolve2: core_v1.left.attachment.front.attachment.front.attachment.front.attachment.front.attachment.front.attachment
                                                  type: FixedBrick
                                                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                                  orientation: -90
                                                  children:
                                                    1:  # revolve2 front
                                                      id: Hinge7  # revolve2: core_v1.left.attachment.front.attachment.front.attachment.front.attachment.front.attachment.front.attachment.front
                                                      type: ActiveHinge
                                                      params: {red: 1.0, green: 1.0, blue: 1.0}
                                                      orientation: 0
                                                      children:
                                                        1:  # revolve2 attachment
                                                          id: Brick7  # revolve2: core_v1.left.attachment.front.attachment.front.attachment.front.attachment.front.attachment.front.attachment.front.attachment
                                                          type: FixedBrick
                                                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                                          orientation: 0
                                                          children:
                                                            1:  # revolve2 front
                                                              id: Hinge8  # revolve2: core_v1.left.attachment.front.attachment.front.attachment.front.attachment.front.attachment.front.attachment.front.attachment.front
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
    # 15 weights (hinges, then coupled pairs; see SOURCES.md), uniform [0, 1]:
    # numpy default_rng([crc32('snake'), 17]), the best of 64 seeds (SOURCES.md)
    weights: [0.189256, 0.659951, 0.803352, 0.730415, 0.300764, 0.902629, 0.502284, 0.219554, 0.817498, 0.364602, 0.797003, 0.555905, 0.776069, 0.384928, 0.310402]
