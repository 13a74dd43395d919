---
body:
  id          : Core
  type        : Core
  children    :
    2:
      slot        : 0
      id          : Leg00Joint
      type        : ActiveHinge
      orientation : 0
      children    :
        1:
          slot        : 0
          id          : Leg00
          type        : FixedBrick
          orientation : 0
          children    :
            1:
              id          : Leg001Joint
              type        : ActiveHinge
              orientation : 90
              children    :
                1:
                  id          : Leg001
                  type        : FixedBrick
                  orientation : -90
                  children    :
                    1:
                      id          : Leg002Joint
                      type        : ActiveHinge
                      orientation : 0
                      children    :
                        1:
                          id          : Leg002
                          type        : FixedBrick
                          orientation : 0
    3:
      slot        : 0
      id          : Leg01Joint
      type        : ActiveHinge
      orientation : 0
      children    :
        1:
          slot        : 0
          id          : Leg01
          type        : FixedBrick
          orientation : 0
          children    :
            1:
              id          : Leg011Joint
              type        : ActiveHinge
              orientation : 90
              children    :
                1:
                  id          : Leg011
                  type        : FixedBrick
                  orientation : -90
                  children    :
                    1:
                      id          : Leg012Joint
                      type        : ActiveHinge
                      orientation : 0
                      children    :
                        1:
                          id          : Leg012
                          type        : FixedBrick
                          orientation : 0
    1:
      slot        : 0
      id          : BodyJoint0
      type        : ActiveHinge
      orientation : 90
      children    :
        1:
          slot        : 0
          id          : Body0
          type        : FixedBrick
          orientation : -90
          children    :
            1:
              slot        : 0
              id          : BodyJoint1
              type        : ActiveHinge
              orientation : 0
              children    :
                1:
                  slot        : 0
                  id          : Body1
                  type        : FixedBrick
                  orientation : 0
                  children    :
                    1:
                      slot        : 0
                      id          : BodyJoint2
                      type        : ActiveHinge
                      orientation : 90
                      children    :
                        1:
                          slot        : 0
                          id          : Body2
                          type        : FixedBrick
                          orientation : -90
                          children    :
                            1:
                              id          : BodyJoint3
                              type        : ActiveHinge
                              orientation : 0
                              children    :
                                1:
                                  slot        : 0
                                  id          : Body3
                                  type        : FixedBrick
                                  orientation : 0
                                  children:
                                    2:
                                      slot        : 0
                                      id          : Leg10Joint
                                      type        : ActiveHinge
                                      orientation : 0
                                      children    :
                                        1:
                                          slot        : 0
                                          id          : Leg10
                                          type        : FixedBrick
                                          orientation : 0
                                          children    :
                                            1:
                                              id          : Leg101Joint
                                              type        : ActiveHinge
                                              orientation : 90
                                              children    :
                                                1:
                                                  id          : Leg101
                                                  type        : FixedBrick
                                                  orientation : -90
                                                  children    :
                                                    1:
                                                      id          : Leg102Joint
                                                      type        : ActiveHinge
                                                      orientation : 0
                                                      children    :
                                                        1:
                                                          id          : Leg102
                                                          type        : FixedBrick
                                                          orientation : 0
                                    3:
                                      slot        : 0
                                      id          : Leg11Joint
                                      type        : ActiveHinge
                                      orientation : 0
                                      children    :
                                        1:
                                          slot        : 0
                                          id          : Leg11
                                          type        : FixedBrick
                                          orientation : 0
                                          children    :
                                            1:
                                              id          : Leg111Joint
                                              type        : ActiveHinge
                                              orientation : 90
                                              children    :
                                                1:
                                                  id          : Leg111
                                                  type        : FixedBrick
                                                  orientation : -90
                                                  children    :
                                                    1:
                                                      id          : Leg112Joint
                                                      type        : ActiveHinge
                                                      orientation : 0
                                                      children    :
                                                        1:
                                                          id          : Leg112
                                                          type        : FixedBrick
                                                          orientation : 0