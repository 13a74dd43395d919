---
# Revolve2's garrix_v1 (revolve2-standards 1.2.4, revolve2/standards/modular_robots_v1.py:306),
# generated with Revolve's modules (sizes and masses): see SOURCES.md.
# 15 modules: 10 active hinges, 4 bricks.
id: garrix_v1
body:
  id: Core  # revolve2: core_v1
  type: Core
  params: {red: 1.0, green: 0.1961, blue: 0.1961}
  children:
    1:  # revolve2 front
      id: Hinge1  # revolve2: core_v1.front
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 90
    3:  # revolve2 left
      id: Hinge2  # revolve2: core_v1.left
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 90
      children:
        1:  # revolve2 attachment
          id: Hinge3  # revolve2: core_v1.left.attachment
          type: ActiveHinge
          params: {red: 1.0, green: 1.0, blue: 1.0}
          orientation: 0
          children:
            1:  # revolve2 attachment
              id: Hinge4  # revolve2: core_v1.left.attachment.attachment
              type: ActiveHinge
              params: {red: 1.0, green: 1.0, blue: 1.0}
              orientation: -90
              children:
                1:  # revolve2 attachment
                  id: Brick1  # revolve2: core_v1.left.attachment.attachment.attachment
                  type: FixedBrick
                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                  orientation: 0
                  children:
                    1:  # revolve2 front
                      id: Brick2  # revolve2: core_v1.left.attachment.attachment.attachment.front
                      type: FixedBrick
                      params: {red: 0.1961, green: 0.1961, blue: 1.0}
                      orientation: 0
                    3:  # revolve2 left
                      id: Hinge5  # revolve2: core_v1.left.attachment.attachment.attachment.left
                      type: ActiveHinge
                      params: {red: 1.0, green: 1.0, blue: 1.0}
                      orientation: 0
                      children:
                        1:  # revolve2 attachment
                          id: Brick3  # revolve2: core_v1.left.attachment.attachment.attachment.left.attachment
                          type: FixedBrick
                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                          orientation: 0
                          children:
                            1:  # revolve2 front
                              id: Hinge7  # revolve2: core_v1.left.attachment.attachment.attachment.left.attachment.front
                              type: ActiveHinge
                              params: {red: 1.0, green: 1.0, blue: 1.0}
                              orientation: 90
                            2:  # revolve2 right
                              id: Hinge6  # revolve2: core_v1.left.attachment.attachment.attachment.left.attachment.right
                              type: ActiveHinge
                              params: {red: 1.0, green: 1.0, blue: 1.0}
                              orientation: 90
                            3:  # revolve2 left
                              id: Hinge8  # revolve2: core_v1.left.attachment.attachment.attachment.left.attachment.left
                              type: ActiveHinge
                              params: {red: 1.0, green: 1.0, blue: 1.0}
                              orientation: 0
                              children:
                                1:  # revolve2 attachment
                                  id: Hinge9  # revolve2: core_v1.left.attachment.attachment.attachment.left.attachment.left.attachment
                                  type: ActiveHinge
                                  params: {red: 1.0, green: 1.0, blue: 1.0}
                                  orientation: 90
                                  children:
                                    1:  # revolve2 attachment
                                      id: Hinge10  # revolve2: core_v1.left.attachment.attachment.attachment.left.attachment.left.attachment.attachment
                                      type: ActiveHinge
                                      params: {red: 1.0, green: 1.0, blue: 1.0}
                                      orientation: -90
                                      children:
                                        1:  # revolve2 attachment
                                          id: Brick4  # revolve2: core_v1.left.attachment.attachment.attachment.left.attachment.left.attachment.attachment.attachment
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
    # 23 weights (hinges, then coupled pairs; see SOURCES.md), uniform [0, 1]:
    # numpy default_rng([crc32('garrix'), 45]), the best of 64 seeds (SOURCES.md)
    weights: [0.72586, 0.438028, 0.946339, 0.033812, 0.582567, 0.021397, 0.731267, 0.18252, 0.893597, 0.498257, 0.856697, 0.776958, 0.783207, 0.677472, 0.627951, 0.954182, 0.35081, 0.277072, 0.651706, 0.849038, 0.467311, 0.896756, 0.877982]
