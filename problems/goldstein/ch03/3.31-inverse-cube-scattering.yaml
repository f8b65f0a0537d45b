source: {document: goldstein-solutions, chapter: 3, problem: "3.31", page: 84}
title: "Scattering by the repulsive central force f = k r^-3: sigma(Theta) dTheta = (k/2E)(1 - x) dx/(x^2 (2 - x)^2 sin pi x)"
# Pages: the problem opens on page 84; Theta(s) and s(x) are on page 85, ds/dTheta and sigma on page 86.
dimensions: true
symbols:
  s: {positive: true, dimension: L}
  k: {positive: true, dimension: "M*L**4/T**2"}
  E: {positive: true, dimension: "M*L**2/T**2"}
  rm: {positive: true, dimension: L}
  r: {positive: true, dimension: L}
  x: {positive: true, range: [0.01, 0.99], dimension: 1}
claims:
  - id: potential
    kind: identity
    text: "What is V(r) for our central force of f = k/r^3? It's found from -dV/dr = f: V(r) = k/(2r^2)"
    lhs: "-diff(k/(2*r**2), r)"
    rhs: "k/r**3"
  - id: turning-radius
    kind: identity
    text: "E = (1/2) m r_m^2 theta'^2 + k/(2 r_m^2) = s^2 E/r_m^2 + k/(2 r_m^2); we can solve for s^2 + k/2E: r_m^2 = s^2 + k/2E"
    note: "Checked as: r_m = sqrt(s^2 + k/2E) satisfies the printed energy equation at the turning point."
    given: {rm: "sqrt(s**2 + k/(2*E))"}
    lhs: "s**2*E/rm**2 + k/(2*rm**2)"
    rhs: E
  - id: theta-integral
    kind: derivation
    text: >-
      Theta(s) = pi - 2 int_{r_m}^inf s dr/(r sqrt(r^2 - r_m^2)) = pi - 2s [(1/r_m) cos^-1(r_m/r)]_{r_m}^inf = pi - 2s (1/r_m)(pi/2)
    note: >-
      The bracket is written out as its values at the limits, (1/r_m)(cos^-1(0) - cos^-1(1)). SymPy proves the first
      step (doit). Maxima evaluates the integral but leaves the residue i (log 4 - 2 log 2) s/r_m, which it does not
      reduce to 0 (with logexpand false it does not expand log 4); the other steps both backends prove.
    steps:
      - "pi - 2*integrate(s/(r*sqrt(r**2 - rm**2)), (r, rm, oo))"
      - "pi - 2*s*(acos(0)/rm - acos(1)/rm)"
      - "pi - 2*s*(1/rm)*(pi/2)"
  - id: theta-of-s
    kind: identity
    text: "Theta(s) = pi - 2s (1/r_m)(pi/2) = pi (1 - s/sqrt(s^2 + k/2E))"
    given: {rm: "sqrt(s**2 + k/(2*E))"}
    lhs: "pi - 2*s*(1/rm)*(pi/2)"
    rhs: "pi*(1 - s/sqrt(s**2 + k/(2*E)))"
  - id: s-squared
    kind: identity
    text: "x = Theta/pi = 1 - s/sqrt(s^2 + k/2E); s^2 = (s^2 + k/2E)(1 - x)^2 -> s^2 = (k/2E)(1 - x)^2/(1 - (1 - x)^2)"
    given: {x: "1 - s/sqrt(s**2 + k/(2*E))"}
    lhs: ["s**2", "s**2"]
    rhs: ["(s**2 + k/(2*E))*(1 - x)**2", "k/(2*E)*(1 - x)**2/(1 - (1 - x)**2)"]
  - id: s-root
    kind: identity
    text: "s^2 = (k/2E)(1 - x)^2/(1 - (1 - x)^2) -> s = sqrt(k/2E) (1 - x)/sqrt(x(2 - x))"
    note: >-
      The root of the previous line. The positive root (1 - x) of (1 - x)^2 needs x < 1: x = Theta/pi with the
      scattering angle 0 < Theta < pi, and s > 0 (the printed s is positive only for x < 1), hence the where.
      Maxima proves it (factor-real) using x < 1; SymPy cannot use a condition x < 1 (it is no SymPy assumption)
      and leaves sqrt((1 - x)^2) unsimplified (unknown).
    where: ["x < 1"]
    lhs: "sqrt(k/(2*E)*(1 - x)**2/(1 - (1 - x)**2))"
    rhs: "sqrt(k/(2*E))*(1 - x)/sqrt(x*(2 - x))"
  - id: s-of-x
    kind: identity
    text: "s = sqrt(k/2E) (1 - x)/sqrt(x(2 - x)) inverts x = 1 - s/sqrt(s^2 + k/2E)"
    note: >-
      The same printed line checked on the orbit: with x = x(s) put in, the printed s(x) gives back s.
      SymPy proves it (simplify); Maxima leaves nested radicals sqrt((sqrt(2Es^2 + k) -+ sqrt(2E) s)/sqrt(2E)) that
      it does not combine (unknown).
    given: {x: "1 - s/sqrt(s**2 + k/(2*E))"}
    lhs: s
    rhs: "sqrt(k/(2*E))*(1 - x)/sqrt(x*(2 - x))"
  - id: dtheta-ds-printed
    kind: derivation
    text: >-
      dTheta/ds = pi s (-(1/2)(s^2 + k/2E)^(-3/2)) 2s + pi/sqrt(s^2 + k/2E) = (-pi s^2 + pi (s^2 + k/2E))/(s^2 + k/2E)^(3/2)
      = pi (k/2E)/(s^2 + k/2E)^(3/2)
    expect: false
    consequence: step
    erratum: >-
      Sign: from Theta = pi (1 - s/sqrt(s^2 + k/2E)), dTheta/ds = -pi (k/2E)/(s^2 + k/2E)^(3/2) (Theta decreases as s
      grows); the printed chain is -dTheta/ds = |dTheta/ds|. Harmless, since sigma takes |ds/dTheta|.
    steps:
      - "diff(pi*(1 - s/sqrt(s**2 + k/(2*E))), s)"
      - "pi*s*(-1/2*(s**2 + k/(2*E))**(-3/2))*2*s + pi/sqrt(s**2 + k/(2*E))"
      - "(-pi*s**2 + pi*(s**2 + k/(2*E)))/(s**2 + k/(2*E))**(3/2)"
      - "pi*k/(2*E)/(s**2 + k/(2*E))**(3/2)"
  - id: dtheta-ds-corrected
    kind: derivation
    text: "(corrected) |dTheta/ds| = -dTheta/ds = the printed chain; so |ds/dTheta| = 2E (s^2 + k/2E)^(3/2)/(pi k)"
    corrects: dtheta-ds-printed
    steps:
      - "-diff(pi*(1 - s/sqrt(s**2 + k/(2*E))), s)"
      - "pi*s*(-1/2*(s**2 + k/(2*E))**(-3/2))*2*s + pi/sqrt(s**2 + k/(2*E))"
      - "(-pi*s**2 + pi*(s**2 + k/(2*E)))/(s**2 + k/(2*E))**(3/2)"
      - "pi*k/(2*E)/(s**2 + k/(2*E))**(3/2)"
      - "1/(2*E*(s**2 + k/(2*E))**(3/2)/(pi*k))"
  - id: s2k-of-x
    kind: derivation
    text: "Putting everything in terms of x, s^2 + k/2E = (k/2E)(1 - x)^2/(x(2 - x)) + k/2E = (k/2E) 1/(x(2 - x))"
    given: {x: "1 - s/sqrt(s**2 + k/(2*E))"}
    steps:
      - "s**2 + k/(2*E)"
      - "k/(2*E)*(1 - x)**2/(x*(2 - x)) + k/(2*E)"
      - "k/(2*E)*1/(x*(2 - x))"
  - id: sigma-x
    kind: identity
    text: >-
      sigma(Theta) = s/sin Theta |ds/dTheta| = [sqrt(k/2E)(1 - x)/sqrt(x(2 - x))]/sin pi x * 2E (s^2 + k/2E)^(3/2)/(pi k)
      = [sqrt(k/2E)(1 - x)/sqrt(x(2 - x))]/sin pi x * 2E ((k/2E) 1/(x(2 - x)))^(3/2)/(pi k)
    note: >-
      Checked with s = s(x) of s-root in both; x < 1 as in s-root. Numeric: as for sigma-final, the power of a
      sum with positive factors is split by neither backend (Maxima's factor-real is refused the radicand).
    where: ["x < 1"]
    given: {sx: "sqrt(k/(2*E))*(1 - x)/sqrt(x*(2 - x))"}
    lhs: "sx/sin(pi*x)*2*E*(sx**2 + k/(2*E))**(3/2)/(pi*k)"
    rhs: "sqrt(k/(2*E))*(1 - x)/sqrt(x*(2 - x))/sin(pi*x)*2*E*(k/(2*E)*1/(x*(2 - x)))**(3/2)/(pi*k)"
  - id: sigma-printed
    kind: identity
    text: >-
      And this most beautiful expression becomes.. sigma(Theta) = (1/sin pi x)(k/2E)^(1/2)(2E/k)(k/2E)^(3/2)
      (1 - x)/sqrt(x(2 - x)) 1/(x(2 - x))^(3/2)
    expect: false
    consequence: step
    erratum: >-
      The factor 1/pi of |ds/dTheta| = 2E (s^2 + k/2E)^(3/2)/(pi k), present in the line before, is lost here and in
      the next line sigma = (k/2E)(1 - x)/(sin pi x (x(2 - x))^2). The correct sigma(Theta) carries 1/pi; with it,
      dTheta = pi dx gives the printed (and Goldstein's) final sigma(Theta) dTheta, see sigma-final.
    where: ["x < 1"]
    lhs: "sqrt(k/(2*E))*(1 - x)/sqrt(x*(2 - x))/sin(pi*x)*2*E*(k/(2*E)*1/(x*(2 - x)))**(3/2)/(pi*k)"
    rhs: "1/sin(pi*x)*(k/(2*E))**(1/2)*(2*E/k)*(k/(2*E))**(3/2)*(1 - x)/sqrt(x*(2 - x))*1/(x*(2 - x))**(3/2)"
  - id: sigma-corrected
    kind: identity
    text: "(corrected) sigma(Theta) = (1/(pi sin pi x))(k/2E)^(1/2)(2E/k)(k/2E)^(3/2)(1 - x)/sqrt(x(2 - x)) 1/(x(2 - x))^(3/2)"
    corrects: sigma-printed
    note: "Maxima proves it (as written) with x < 1; SymPy does not split the power ((k/2E)/(x(2 - x)))^(3/2) (unknown)."
    where: ["x < 1"]
    lhs: "sqrt(k/(2*E))*(1 - x)/sqrt(x*(2 - x))/sin(pi*x)*2*E*(k/(2*E)*1/(x*(2 - x)))**(3/2)/(pi*k)"
    rhs: "1/(pi*sin(pi*x))*(k/(2*E))**(1/2)*(2*E/k)*(k/(2*E))**(3/2)*(1 - x)/sqrt(x*(2 - x))*1/(x*(2 - x))**(3/2)"
  - id: more-algebra
    kind: identity
    text: "After a bit more algebra... sigma(Theta) = (k/2E)(1/sin pi x)(1 - x)/(x(2 - x))^2"
    note: "The algebra between the two printed lines (both without the lost 1/pi) is right."
    lhs: "1/sin(pi*x)*(k/(2*E))**(1/2)*(2*E/k)*(k/(2*E))**(3/2)*(1 - x)/sqrt(x*(2 - x))*1/(x*(2 - x))**(3/2)"
    rhs: "k/(2*E)*1/sin(pi*x)*(1 - x)/(x*(2 - x))**2"
  - id: sigma-final
    kind: identity
    text: "And since we know dTheta = pi dx, sigma(Theta) dTheta = (k/2E)(1 - x) dx/(x^2 (2 - x)^2 sin pi x)"
    note: >-
      Checked as sigma(Theta) pi = printed coefficient of dx, with sigma(Theta) = s/sin Theta |ds/dTheta| =
      s(x)/sin(pi x) 2E (s(x)^2 + k/2E)^(3/2)/(pi k) (the lines that keep the 1/pi), s(x) from s-root; x < 1 as there.
      Numeric: neither backend proves it. SymPy cannot use x < 1, so it does not split
      (k/2E (1 - x)^2/(x(2 - x)) + k/2E)^(3/2) into powers of its positive factors; Maxima's factor-real did, but
      through a domain: real rewrite of a square root of an odd power of the negative x - 2, which is unsound in
      general, and that strategy is now refused such radicands.
    where: ["x < 1"]
    given:
      sx: "sqrt(k/(2*E))*(1 - x)/sqrt(x*(2 - x))"
      sigma: "sx/sin(pi*x)*2*E*(sx**2 + k/(2*E))**(3/2)/(pi*k)"
    lhs: "sigma*pi"
    rhs: "k/(2*E)*(1 - x)/(x**2*(2 - x)**2*sin(pi*x))"
unchecked:
  - text: "The differential cross section is given by Goldstein (3.93), sigma(Theta) = (s/sin Theta)|ds/dTheta|, and Theta(s) by Goldstein (3.96)"
    reason: "textbook formulas quoted; they are applied in the claims above"
  - text: "theta'^2 = 2 s^2 E/(m r_m^4) (from Goldstein page 113)"
    reason: "quoted from the textbook; used only inside turning-radius"
