# Robot V with every joint at 0 (engine convention): the legs stretched out in the body plane.
schema_version: 1
name: zero
description: every joint at 0 deg; the robot rests on its lowest point
legs: {}
