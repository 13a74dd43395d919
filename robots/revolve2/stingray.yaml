---
# Revolve2's stingray_v1 (revolve2-standards 1.2.4, revolve2/standards/modular_robots_v1.py:599),
# generated with Revolve's modules (sizes and masses): see SOURCES.md.
# 15 modules: 9 active hinges, 5 bricks.
id: stingray_v1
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
          orientation: -90
          children:
            1:  # revolve2 attachment
              id: Brick1  # revolve2: core_v1.right.attachment.attachment
              type: FixedBrick
              params: {red: 0.1961, green: 0.1961, blue: 1.0}
              orientation: 0
              children:
                1:  # revolve2 front
                  id: Brick3  # revolve2: core_v1.right.attachment.attachment.front
                  type: FixedBrick
                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                  orientation: 0
                  children:
                    1:  # revolve2 front
                      id: Hinge6  # revolve2: core_v1.right.attachment.attachment.front.front
                      type: ActiveHinge
                      params: {red: 1.0, green: 1.0, blue: 1.0}
                      orientation: 90
                    2:  # revolve2 right
                      id: Hinge5  # revolve2: core_v1.right.attachment.attachment.front.right
                      type: ActiveHinge
                      params: {red: 1.0, green: 1.0, blue: 1.0}
                      orientation: 90
                    3:  # revolve2 left
                      id: Hinge7  # revolve2: core_v1.right.attachment.attachment.front.left
                      type: ActiveHinge
                      params: {red: 1.0, green: 1.0, blue: 1.0}
                      orientation: 0
                      children:
                        1:  # revolve2 attachment
                          id: Brick4  # revolve2: core_v1.right.attachment.attachment.front.left.attachment
                          type: FixedBrick
                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                          orientation: 0
                          children:
                            1:  # revolve2 front
                              id: Hinge9  # revolve2: core_v1.right.attachment.attachment.front.left.attachment.front
                              type: ActiveHinge
                              params: {red: 1.0, green: 1.0, blue: 1.0}
                              orientation: 0
                              children:
                                1:  # revolve2 attachment
                                  id: Brick5  # revolve2: core_v1.right.attachment.attachment.front.left.attachment.front.attachment
                                  type: FixedBrick
                                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                  orientation: 0
                            2:  # revolve2 right
                              id: Hinge8  # revolve2: core_v1.right.attachment.attachment.front.left.attachment.right
                              type: ActiveHinge
                              params: {red: 1.0, green: 1.0, blue: 1.0}
                              orientation: 90
                2:  # revolve2 right
                  id: Brick2  # revolve2: core_v1.right.attachment.attachment.right
                  type: FixedBrick
                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                  orientation: 0
                3:  # revolve2 left
                  id: Hinge4  # revolve2: core_v1.right.attachment.attachment.left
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
    # 18 weights (hinges, then coupled pairs; see SOURCES.md), uniform [0, 1]:
    # numpy default_rng([crc32('stingray'), 23]), the best of 64 seeds (SOURCES.md)
    weights: [0.880691, 0.03469, 0.959904, 0.737308, 0.04169, 0.197762, 0.648983, 0.917995, 0.889221, 0.697447, 0.482062, 0.72319, 0.015746, 0.968153, 0.167034, 0.119218, 0.520444, 0.713005]
