source: {document: tests, chapter: 0, problem: holonomic, page: 1}
symbols: {a: positive, x: real, y: real, z: real}
coordinates: [X, Y, theta, phi]
claims:
  - id: exact
    kind: holonomic
    text: x dx + y dy = 0 is integrable
    pfaffian: {x: x, y: y, z: 0}
    test: {verdict: proved}
  - id: integrating-factor
    kind: holonomic
    text: y dx - x dy + 0 dz has an integrating factor
    pfaffian: {x: y, y: "-x", z: 0}
    test: {verdict: proved}
  - id: contact-form
    kind: holonomic
    text: dz - y dx is not integrable
    pfaffian: {z: 1, x: "-y", y: 0}
    expect: false
    consequence: step
    erratum: (test) dz - y dx is the standard nonintegrable contact form
    test: {verdict: refuted}
  - id: rolling-disk
    kind: holonomic
    text: the rolling disk, dX - a sin(theta) dphi = 0 and dY + a cos(theta) dphi = 0, is nonholonomic
    pfaffian:
      - {X: 1, phi: "-a*sin(theta)"}
      - {Y: 1, phi: "a*cos(theta)"}
    expect: false
    consequence: step
    erratum: (test) the rolling disk is the standard nonholonomic example
    test: {verdict: refuted}
  - id: rolling-disk-nonholonomic
    kind: holonomic
    text: the rolling disk is nonholonomic, stated as such
    integrable: false
    pfaffian:
      - {X: 1, phi: "-a*sin(theta)"}
      - {Y: 1, phi: "a*cos(theta)"}
    test: {verdict: proved}
  - id: exact-claimed-nonholonomic
    kind: holonomic
    text: x dx + y dy = 0 is nonholonomic (false)
    integrable: false
    pfaffian: {x: x, y: y, z: 0}
    test: {verdict: refuted}
  - id: time-dependent
    kind: holonomic
    text: dx + t dy = 0 is not integrable once t joins the variables (false as a holonomic claim)
    pfaffian: {x: 1, y: t}
    test: {verdict: refuted}
