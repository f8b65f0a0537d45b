source: {document: goldstein-solutions, chapter: 1, problem: "1.17", page: 33}
title: Recoil of a nucleus after beta decay with the electron and neutrino at right angles
dimensions: true
symbols:
  pe: {positive: true, dimension: "M*L/T"}
  pn: {positive: true, dimension: "M*L/T"}
  u: {positive: true, dimension: "M*L/T"}
  M: {positive: true, dimension: M}
claims:
  - id: recoil-momentum
    kind: value
    text: "Place the neutrino on the x-axis, the electron on the y axis; by Pythagoras the nucleus recoils with a momentum of 2 MeV/c"
    note: >-
      Page 33 estimated from the page breaks after the marker of page 32. sqrt(1.73^2 + 1.00^2) = 1.998, rounded
      to 2.
    given: {pe: 1.73, pn: 1.00}
    expr: "sqrt(pe**2 + pn**2)"
    value: 2
    rounded: true
    survivors: >-
      drop-term @ expr (the neutrino's pn^2 dropped: sqrt(pe^2) = 1.73): weak by the text. The text gives the recoil
      momentum as 2 MeV/c, an integer rounded to units (sqrt(1.73^2 + 1.00^2) = 1.998), so it holds to +-0.5, and
      1.73, the electron's momentum alone, rounds to 2 as well; no transcription of the printed '2' can tell them
      apart. That both momenta enter is checked by the printed angle tan^-1(1.73/1) = 60 degrees (claim angle).
  - id: angle
    kind: value
    text: "theta = tan^-1 (1.73/1) = 60 (degrees) from the x axis"
    given: {pe: 1.73, pn: 1.00}
    expr: "atan(pe/pn)*180/pi"
    value: 60
    rounded: true
  - id: recoil-direction
    kind: value
    text: "The nucleus goes in the opposite direction of the vector that makes an angle 60 with the x axis. This is 240 from the x-axis."
    note: "The recoil momentum is -(pn, pe); its polar angle, taken in [0, 360), is atan2(-pe, -pn) + 360 degrees."
    given: {pe: 1.73, pn: 1.00}
    expr: "atan2(-pe, -pn)*180/pi + 360"
    value: 240
    rounded: true
  - id: kinetic-energy
    kind: value
    text: "T = p^2/2m = [2(5.34e-22)]^2/(2 . 3.9e-25) . (1 MeV/1.6e-13 J) . (1e6 eV/1 MeV) = 9.13 eV"
    note: >-
      u is the MeV/c in kg m/s, M the mass of the nucleus.
    given: {u: 5.34e-22, M: 3.9e-25}
    expr: "(2*u)**2/(2*M)/1.6e-13*1e6"
    value: 9.13
    expect: false
    consequence: rounding
    erratum: "The printed expression evaluates to 9.1396 eV, which rounds to 9.14 eV, not 9.13 eV."
  - id: kinetic-energy-corrected
    kind: value
    text: "(corrected) T = [2(5.34e-22)]^2/(2 . 3.9e-25) J = 9.14 eV"
    corrects: kinetic-energy
    given: {u: 5.34e-22, M: 3.9e-25}
    expr: "(2*u)**2/(2*M)/1.6e-13*1e6"
    value: 9.14
unchecked:
  - text: "If you draw a diagram you'll see that the nucleus recoils in the opposite direction of the vector made by the electron plus the neutrino emission."
    reason: momentum conservation stated in prose; its consequences (magnitude and direction) are checked
