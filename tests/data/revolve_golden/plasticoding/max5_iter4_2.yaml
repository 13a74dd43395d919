id: robot_1026
body:
  id: '1'
  type: CoreComponent
  orientation: 0
  params:
    blue: 0
    green: 1
    red: 1
  children:
    2:
      id: '2'
      type: ActiveHinge
      orientation: 90
      params:
        blue: 0
        green: 0
        red: 0.7
      children:
        1:
          id: '3'
          type: ActiveHinge
          orientation: 270
          params:
            blue: 0.58
            green: 0.08
            red: 1
          children:
            1:
              id: '4'
              type: ActiveHinge
              orientation: 90
              params:
                blue: 0
                green: 0
                red: 0.7
              children:
                1:
                  id: '5'
                  type: ActiveHinge
                  orientation: 0
                  params:
                    blue: 0
                    green: 0
                    red: 0.7
    3:
      id: 1s3
      type: TouchSensor
      orientation: 0
      params:
        blue: 0.7
        green: 0.7
        red: 0.7
brain:
  type: neural-network
  neurons:
    node1:
      id: node1
      layer: input
      part_id: 1s3
      type: Input
    node2:
      id: node2
      layer: output
      part_id: '2'
      type: Oscillator
    node3:
      id: node3
      layer: output
      part_id: '3'
      type: Oscillator
    node4:
      id: node4
      layer: output
      part_id: '4'
      type: Oscillator
    node5:
      id: node5
      layer: output
      part_id: '5'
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
    weight: -0.8095825462558905
  - dst: node2
    src: node2
    weight: 0.5421747973432822
  - dst: node3
    src: node1
    weight: 1
  - dst: node3
    src: node3
    weight: 0.6594272274764035
  - dst: node4
    src: node1
    weight: -0.19751853688735221
  - dst: node4
    src: node4
    weight: -0.6131522602126622
  - dst: node5
    src: node1
    weight: 1
  params:
    node2:
      amplitude: 9.228055841032386
      period: 4.728015001526873
      phase_offset: 2.286992972166592
    node3:
      amplitude: 10
      period: 5.060244720006693
      phase_offset: 10
    node4:
      amplitude: 9.69899454706048
      period: 6.039535515146021
      phase_offset: 1.3567814201350257
    node5:
      amplitude: 9.420511461047962
      period: 7.897165279377347
      phase_offset: 6.537813888916263
