---
# Revolve2's penguin_v1 (revolve2-standards 1.2.4, revolve2/standards/modular_robots_v1.py:426),
# generated with Revolve's modules (sizes and masses): see SOURCES.md.
# 19 modules: 12 active hinges, 6 bricks.
id: penguin_v1
body:
  id: Core  # revolve2: core_v1
  type: Core
  params: {red: 1.0, green: 0.1961, blue: 0.1961}
  children:
    2:  # revolve2 right
      id: Brick1  # revolve2: core_v1.right
      type: FixedBrick
      params: {red: 0.1961, green: 0.1961, blue: 1.0}
      orientation: 0
      children:
        3:  # revolve2 left
          id: Hinge1  # revolve2: core_v1.right.left
          type: ActiveHinge
          params: {red: 1.0, green: 1.0, blue: 1.0}
          orientation: 90
          children:
            1:  # revolve2 attachment
              id: Hinge2  # revolve2: core_v1.right.left.attachment
              type: ActiveHinge
              params: {red: 1.0, green: 1.0, blue: 1.0}
              orientation: -90
              children:
                1:  # revolve2 attachment
                  id: Brick2  # revolve2: core_v1.right.left.attachment.attachment
                  type: FixedBrick
                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                  orientation: 0
                  children:
                    2:  # revolve2 right
                      id: Hinge3  # revolve2: core_v1.right.left.attachment.attachment.right
                      type: ActiveHinge
                      params: {red: 1.0, green: 1.0, blue: 1.0}
                      orientation: 0
                    3:  # revolve2 left
                      id: Hinge4  # revolve2: core_v1.right.left.attachment.attachment.left
                      type: ActiveHinge
                      params: {red: 1.0, green: 1.0, blue: 1.0}
                      orientation: 90
                      children:
                        1:  # revolve2 attachment
                          id: Hinge5  # revolve2: core_v1.right.left.attachment.attachment.left.attachment
                          type: ActiveHinge
                          params: {red: 1.0, green: 1.0, blue: 1.0}
                          orientation: -90
                          children:
                            1:  # revolve2 attachment
                              id: Hinge6  # revolve2: core_v1.right.left.attachment.attachment.left.attachment.attachment
                              type: ActiveHinge
                              params: {red: 1.0, green: 1.0, blue: 1.0}
                              orientation: 90
                              children:
                                1:  # revolve2 attachment
                                  id: Brick3  # revolve2: core_v1.right.left.attachment.attachment.left.attachment.attachment.attachment
                                  type: FixedBrick
                                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                  orientation: -90
                                  children:
                                    1:  # revolve2 front
                                      id: Hinge7  # revolve2: core_v1.right.left.attachment.attachment.left.attachment.attachment.attachment.front
                                      type: ActiveHinge
                                      params: {red: 1.0, green: 1.0, blue: 1.0}
                                      orientation: 90
                                      children:
                                        1:  # revolve2 attachment
                                          id: Brick4  # revolve2: core_v1.right.left.attachment.attachment.left.attachment.attachment.attachment.front.attachment
                                          type: FixedBrick
                                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                          orientation: -90
                                    2:  # revolve2 right
                                      id: Hinge8  # revolve2: core_v1.right.left.attachment.attachment.left.attachment.attachment.attachment.right
                                      type: ActiveHinge
                                      params: {red: 1.0, green: 1.0, blue: 1.0}
                                      orientation: 0
                                      children:
                                        1:  # revolve2 attachment
                                          id: Hinge9  # revolve2: core_v1.right.left.attachment.attachment.left.attachment.attachment.attachment.right.attachment
                                          type: ActiveHinge
                                          params: {red: 1.0, green: 1.0, blue: 1.0}
                                          orientation: 0
                                          children:
                                            1:  # revolve2 attachment
                                              id: Hinge10  # revolve2: core_v1.right.left.attachment.attachment.left.attachment.attachment.attachment.right.attachment.attachment
                                              type: ActiveHinge
                                              params: {red: 1.0, green: 1.0, blue: 1.0}
                                              orientation: 90
                                              children:
                                                1:  # revolve2 attachment
                                                  id: Brick5  # revolve2: core_v1.right.left.attachment.attachment.left.attachment.attachment.attachment.right.attachment.attachment.attachment
                                                  type: FixedBrick
                                                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                                  orientation: -90
                                                  children:
                                                    2:  # revolve2 right
                                                      id: Brick6  # revolve2: core_v1.right.left.attachment.attachment.left.attachment.attachment.attachment.right.attachment.attachment.attachment.right
                                                      type: FixedBrick
                                                      params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                                      orientation: 0
                                                      children:
                                                        1:  # revolve2 front
                                                          id: Hinge12  # revolve2: core_v1.right.left.attachment.attachment.left.attachment.attachment.attachment.right.attachment.attachment.attachment.right.front
                                                          type: ActiveHinge
                                                          params: {red: 1.0, green: 1.0, blue: 1.0}
                                                          orientation: 90
                                                    3:  # revolve2 left
                                                      id: Hinge11  # revolve2: core_v1.right.left.attachment.attachment.left.attachment.attachment.attachment.right.attachment.attachment.attachment.left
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
    # 21 weights (hinges, then coupled pairs; see SOURCES.md), uniform [0, 1]:
    # numpy default_rng([crc32('penguin'), 22]), the best of 64 seeds (SOURCES.md)
    weights: [0.062646, 0.975645, 0.531214, 0.204939, 0.787864, 0.904275, 0.524777, 0.541449, 0.138843, 0.977634, 0.314725, 0.156789, 0.615751, 0.13122, 0.231656, 0.775785, 0.541844, 0.386791, 0.181305, 0.713191, 0.323037]
