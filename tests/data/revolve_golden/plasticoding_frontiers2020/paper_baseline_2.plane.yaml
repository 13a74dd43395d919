id: robot_2011
body:
  id: '1'
  type: CoreComponent
  orientation: 0
  params:
    blue: 0
    green: 1
    red: 1
  children:
    0:
      id: '8'
      type: ActiveHinge
      orientation: 90
      params:
        blue: 0
        green: 0
        red: 0.7
    1:
      id: 1s1
      type: TouchSensor
      orientation: 0
      params:
        blue: 0.7
        green: 0.7
        red: 0.7
    2:
      id: '2'
      type: FixedBrick
      orientation: 0
      params:
        blue: 1
        green: 0
        red: 0
      children:
        1:
          id: '4'
          type: ActiveHinge
          orientation: 90
          params:
            blue: 0
            green: 0
            red: 0.7
        2:
          id: 2s2
          type: TouchSensor
          orientation: 0
          params:
            blue: 0.7
            green: 0.7
            red: 0.7
        3:
          id: '10'
          type: FixedBrick
          orientation: 0
          params:
            blue: 1
            green: 0
            red: 0
          children:
            1:
              id: '12'
              type: ActiveHinge
              orientation: 90
              params:
                blue: 0
                green: 0
                red: 0.7
            2:
              id: '11'
              type: FixedBrick
              orientation: 0
              params:
                blue: 1
                green: 0
                red: 0
              children:
                1:
                  id: '13'
                  type: ActiveHinge
                  orientation: 90
                  params:
                    blue: 0
                    green: 0
                    red: 0.7
                2:
                  id: 11s2
                  type: TouchSensor
                  orientation: 0
                  params:
                    blue: 0.7
                    green: 0.7
                    red: 0.7
            3:
              id: 10s3
              type: TouchSensor
              orientation: 0
              params:
                blue: 0.7
                green: 0.7
                red: 0.7
    3:
      id: '3'
      type: FixedBrick
      orientation: 0
      params:
        blue: 1
        green: 0
        red: 0
      children:
        1:
          id: '9'
          type: ActiveHinge
          orientation: 0
          params:
            blue: 0.58
            green: 0.08
            red: 1
          children:
            1:
              id: '15'
              type: FixedBrick
              orientation: 0
              params:
                blue: 1
                green: 0
                red: 0
        2:
          id: '5'
          type: FixedBrick
          orientation: 0
          params:
            blue: 1
            green: 0
            red: 0
          children:
            1:
              id: '7'
              type: FixedBrick
              orientation: 0
              params:
                blue: 1
                green: 0
                red: 0
            2:
              id: '6'
              type: FixedBrick
              orientation: 0
              params:
                blue: 1
                green: 0
                red: 0
        3:
          id: '14'
          type: FixedBrick
          orientation: 0
          params:
            blue: 1
            green: 0
            red: 0
brain:
  type: neural-network
  neurons:
    node1:
      id: node1
      layer: input
      part_id: 2s2
      type: Input
    node2:
      id: node2
      layer: output
      part_id: '4'
      type: Oscillator
    node3:
      id: node3
      layer: input
      part_id: 1s1
      type: Input
    node4:
      id: node4
      layer: output
      part_id: '8'
      type: Oscillator
    node5:
      id: node5
      layer: output
      part_id: '9'
      type: Oscillator
    node6:
      id: node6
      layer: output
      part_id: '12'
      type: Oscillator
    node7:
      id: node7
      layer: input
      part_id: 11s2
      type: Input
    node8:
      id: node8
      layer: input
      part_id: 10s3
      type: Input
    node9:
      id: node9
      layer: output
      part_id: '13'
      type: Oscillator
    node-core1:
      id: node-core1
      layer: input
      part_id: '1'
      type: Input
    node-core2:
      id: node-core2
      layer: input
      part_id: '1'
      type: Input
    node-core3:
      id: node-core3
      layer: input
      part_id: '1'
      type: Input
    node-core4:
      id: node-core4
      layer: input
      part_id: '1'
      type: Input
    node-core5:
      id: node-core5
      layer: input
      part_id: '1'
      type: Input
    node-core6:
      id: node-core6
      layer: input
      part_id: '1'
      type: Input
  connections:
  - dst: node2
    src: node1
    weight: 1
  - dst: node2
    src: node2
    weight: -0.7489920602654718
  - dst: node2
    src: node3
    weight: 0.40891410847307985
  - dst: node4
    src: node3
    weight: 0.2804974732633836
  - dst: node5
    src: node1
    weight: 1
  - dst: node6
    src: node1
    weight: -0.48700793069366144
  - dst: node2
    src: node7
    weight: -0.031316780924088405
  - dst: node2
    src: node8
    weight: 0.2236638816906915
  - dst: node4
    src: node8
    weight: -0.0567289776054547
  - dst: node9
    src: node8
    weight: 0.8092288326918524
  - dst: node5
    src: node3
    weight: 0.8548281806298081
  params:
    node2:
      amplitude: 3.241636852383316
      period: 1
      phase_offset: 1
    node4:
      amplitude: 1.8829222262747514
      period: 8.050252913110135
      phase_offset: 8.250357661482859
    node5:
      amplitude: 4.992749050068578
      period: 2.4965539573154536
      phase_offset: 9.281803246077832
    node6:
      amplitude: 6.105358466086879
      period: 1.4843605132927724
      phase_offset: 5.853803531768327
    node9:
      amplitude: 1.6167284458080424
      period: 7.192720976998683
      phase_offset: 5.491375351370062
