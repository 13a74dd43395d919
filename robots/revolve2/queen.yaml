---
# Revolve2's queen_v1 (revolve2-standards 1.2.4, revolve2/standards/modular_robots_v1.py:500),
# generated with Revolve's modules (sizes and masses): see SOURCES.md.
# 14 modules: 9 active hinges, 4 bricks.
id: queen_v1
body:
  id: Core  # revolve2: core_v1
  type: Core
  params: {red: 1.0, green: 0.1961, blue: 0.1961}
  children:
    0:  # revolve2 back
      id: Hinge1  # revolve2: core_v1.back
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 90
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
                    2:  # revolve2 right
                      id: Brick2  # revolve2: core_v1.right.attachment.attachment.attachment.right
                      type: FixedBrick
                      params: {red: 0.1961, green: 0.1961, blue: 1.0}
                      orientation: 0
                      children:
                        1:  # revolve2 front
                          id: Brick3  # revolve2: core_v1.right.attachment.attachment.attachment.right.front
                          type: FixedBrick
                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                          orientation: 0
                          children:
                            2:  # revolve2 right
                              id: Hinge7  # revolve2: core_v1.right.attachment.attachment.attachment.right.front.right
                              type: ActiveHinge
                              params: {red: 1.0, green: 1.0, blue: 1.0}
                              orientation: 0
                            3:  # revolve2 left
                              id: Hinge6  # revolve2: core_v1.right.attachment.attachment.attachment.right.front.left
                              type: ActiveHinge
                              params: {red: 1.0, green: 1.0, blue: 1.0}
                              orientation: 0
                        2:  # revolve2 right
                          id: Brick4  # revolve2: core_v1.right.attachment.attachment.attachment.right.right
                          type: FixedBrick
                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                          orientation: 0
                          children:
                            1:  # revolve2 front
                              id: Hinge8  # revolve2: core_v1.right.attachment.attachment.attachment.right.right.front
                              type: ActiveHinge
                              params: {red: 1.0, green: 1.0, blue: 1.0}
                              orientation: 90
                              children:
                                1:  # revolve2 attachment
                                  id: Hinge9  # revolve2: core_v1.right.attachment.attachment.attachment.right.right.front.attachment
                                  type: ActiveHinge
                                  params: {red: 1.0, green: 1.0, blue: 1.0}
                                  orientation: 0
                    3:  # revolve2 left
                      id: Hinge5  # revolve2: core_v1.right.attachment.attachment.attachment.left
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
    # 19 weights (hinges, then coupled pairs; see SOURCES.md), uniform [0, 1]:
    # numpy default_rng([crc32('queen'), 23]), the best of 64 seeds (SOURCES.md)
    weights: [0.88619, 0.26984, 0.866204, 0.750182, 0.868871, 0.037125, 0.28857, 0.521793, 0.060744, 0.075222, 0.1617, 0.12536, 0.826149, 0.51998, 0.412764, 0.879249, 0.993899, 0.346597, 0.991819]
