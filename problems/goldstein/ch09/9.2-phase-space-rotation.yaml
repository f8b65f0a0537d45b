source: {document: goldstein-solutions, chapter: 9, problem: "9.2", page: 128}
title: Rotation in phase space is canonical
symbols:
  q: real
  p: real
  alpha: {real: true, range: [-3, 3]}
  Q: real
  P: real
canonical: {q: [q], p: [p]}
new_canonical: {q: [Q], p: [P]}
claims:
  - id: symplectic
    kind: symplectic
    text: "the transformation satisfies M~ J M = J for any alpha"
    transform: {Q: {tex: 'q\cos\alpha - p\sin\alpha'}, P: {tex: 'q\sin\alpha + p\cos\alpha'}}
  - id: f1
    kind: generating-function
    text: "F1 = -Qq/sin(alpha) + (q^2+Q^2) cot(alpha)/2 generates it"
    type: F1
    F: {tex: '-\frac{Qq}{\sin\alpha} + \frac{(q^2 + Q^2)\cot\alpha}{2}'}
    transform: {Q: {tex: 'q\cos\alpha - p\sin\alpha'}, P: {tex: 'q\sin\alpha + p\cos\alpha'}}
    where: ["sin(alpha) != 0"]
  - id: m-matrix
    kind: identity
    text: "We can find M from zeta = M eta, which is (Q, P) = ((cos(alpha), -sin(alpha)), (sin(alpha), cos(alpha))) (q, p)"
    given: &QP
      Qt: {tex: 'q\cos\alpha - p\sin\alpha'}
      Pt: {tex: 'q\sin\alpha + p\cos\alpha'}
    lhs: [[{tex: '\frac{\partial\,\mathrm{Qt}}{\partial q}'}, {tex: '\frac{\partial\,\mathrm{Qt}}{\partial p}'}], [{tex: '\frac{\partial\,\mathrm{Pt}}{\partial q}'}, {tex: '\frac{\partial\,\mathrm{Pt}}{\partial p}'}]]
    rhs: [[{tex: '\cos\alpha'}, {tex: '-\sin\alpha'}], [{tex: '\sin\alpha'}, {tex: '\cos\alpha'}]]
  - id: j-m-product
    kind: identity
    text: "J = ((0, 1), (-1, 0)); solving MJM we get M(JM) = M((-sin(alpha), cos(alpha)), (-cos(alpha), -sin(alpha)))"
    note: >-
      The OCR lost the tildes. The inner product printed, ((-sin, cos), (-cos, -sin)), is J M~ (J M is ((sin, cos), (-cos, sin))),
      and the outer factor printed next is M itself, so the text computes M J M~; read so. M J M~ = J is equivalent to
      M~ J M = J (the claim symplectic above).
    lhs: {tex: '\begin{pmatrix} 0 & 1 \\ -1 & 0 \end{pmatrix} \operatorname{transpose}\left(\begin{pmatrix} \cos\alpha & -\sin\alpha \\ \sin\alpha & \cos\alpha \end{pmatrix}\right)'}
    rhs: [[{tex: '-\sin\alpha'}, {tex: '\cos\alpha'}], [{tex: '-\cos\alpha'}, {tex: '-\sin\alpha'}]]
  - id: mjm-product
    kind: identity
    text: "MJM = ((cos(alpha), -sin(alpha)), (sin(alpha), cos(alpha))) ((-sin(alpha), cos(alpha)), (-cos(alpha), -sin(alpha))) = ((0, 1), (-1, 0)) = J"
    lhs: {tex: '\begin{pmatrix} \cos\alpha & -\sin\alpha \\ \sin\alpha & \cos\alpha \end{pmatrix} \begin{pmatrix} -\sin\alpha & \cos\alpha \\ -\cos\alpha & -\sin\alpha \end{pmatrix}'}
    rhs: [[0, 1], [-1, 0]]
  - id: p-of-q-and-q
    kind: identity
    text: "Rearranging to solve for p(Q, q) we have p = -Q/sin(alpha) + q cos(alpha)/sin(alpha)"
    note: "Checked on the transformation: with Q = q cos(alpha) - p sin(alpha) the right side gives back p."
    where: ["sin(alpha) != 0"]
    given: {Q: {tex: 'q\cos\alpha - p\sin\alpha'}}
    lhs: {tex: '\frac{-Q}{\sin\alpha} + \frac{q\cos\alpha}{\sin\alpha}'}
    rhs: {tex: 'p'}
  - id: f1-from-p
    kind: identity
    text: "p = dF1/dq; integrating for F1 yields F1 = -Qq/sin(alpha) + q^2 cos(alpha)/(2 sin(alpha)) + g(Q)"
    note: "Checked as dF1/dq = -Q/sin(alpha) + q cos(alpha)/sin(alpha); the arbitrary g(Q) has no q-derivative and is left out."
    where: ["sin(alpha) != 0"]
    lhs: {tex: '\frac{\partial}{\partial q}\left(-\frac{Qq}{\sin\alpha} + \frac{q^2\cos\alpha}{2\sin\alpha}\right)'}
    rhs: {tex: '-\frac{Q}{\sin\alpha} + \frac{q\cos\alpha}{\sin\alpha}'}
  - id: p-new-of-q-and-q
    kind: identity
    text: "P(Q, q): P = q sin(alpha) - Q cos(alpha)/sin(alpha) + q cos^2(alpha)/sin(alpha)"
    note: "Checked on the transformation: with Q = q cos(alpha) - p sin(alpha) the right side gives q sin(alpha) + p cos(alpha)."
    where: ["sin(alpha) != 0"]
    given: {Q: {tex: 'q\cos\alpha - p\sin\alpha'}}
    lhs: {tex: 'q\sin\alpha - \frac{Q\cos\alpha}{\sin\alpha} + \frac{q\cos^2\alpha}{\sin\alpha}'}
    rhs: {tex: 'q\sin\alpha + p\cos\alpha'}
  - id: minus-f1-integral
    kind: identity
    text: "P = -dF1/dQ; integrating, -F1 = qQ sin(alpha) - Q^2 cot(alpha)/2 + qQ(1/sin(alpha) - sin(alpha)) + h(q)"
    note: "Checked as d(-F1)/dQ = P(Q, q) of the line above; the arbitrary h(q) has no Q-derivative and is left out."
    where: ["sin(alpha) != 0"]
    lhs: {tex: '\frac{\partial}{\partial Q}\left(qQ\sin\alpha - \frac{Q^2}{2}\cot\alpha + qQ\left(\frac{1}{\sin\alpha} - \sin\alpha\right)\right)'}
    rhs: {tex: 'q\sin\alpha - \frac{Q\cos\alpha}{\sin\alpha} + \frac{q\cos^2\alpha}{\sin\alpha}'}
  - id: minus-f1-simplified
    kind: derivation
    text: "-F1 = qQ sin(alpha) - Q^2 cot(alpha)/2 + qQ(1/sin(alpha) - sin(alpha)) + h(q) = -Q^2 cot(alpha)/2 + qQ/sin(alpha) + h(q)"
    note: "The arbitrary h(q), the same on both sides, is left out."
    where: ["sin(alpha) != 0"]
    steps:
      - {tex: 'qQ\sin\alpha - \frac{Q^2}{2}\cot\alpha + qQ\left(\frac{1}{\sin\alpha} - \sin\alpha\right)'}
      - {tex: '-\frac{Q^2}{2}\cot\alpha + \frac{qQ}{\sin\alpha}'}
  - id: f1-second-form
    kind: identity
    text: "F1 = Q^2 cot(alpha)/2 - qQ/sin(alpha) + h(q)"
    note: "Checked as -dF1/dQ = P(Q, q); the arbitrary h(q) (whose sign flips with -F1, immaterially) has no Q-derivative and is left out."
    where: ["sin(alpha) != 0"]
    lhs: {tex: '-\frac{\partial}{\partial Q}\left(\frac{Q^2}{2}\cot\alpha - \frac{qQ}{\sin\alpha}\right)'}
    rhs: {tex: 'q\sin\alpha - \frac{Q\cos\alpha}{\sin\alpha} + \frac{q\cos^2\alpha}{\sin\alpha}'}
  - id: f1-at-half-pi
    kind: generating-function
    text: "F1 blows up when alpha = n pi, but otherwise it's ok: at alpha = pi/2 it is F1 = -Qq, and generates Q = -p, P = q"
    note: "The text's answer to 'does your generating function work for both cases': F1 fails at alpha = 0 and works at alpha = pi/2."
    given: {alpha: {tex: '\frac{\pi}{2}'}}
    type: F1
    F: {tex: '-\frac{Qq}{\sin\alpha} + \frac{(q^2 + Q^2)\cot\alpha}{2}'}
    transform: {Q: {tex: 'q\cos\alpha - p\sin\alpha'}, P: {tex: 'q\sin\alpha + p\cos\alpha'}}
  - id: p-of-q-and-p-new
    kind: identity
    text: "F2(q, P, t)'s relevant equations are p = dF2/dq: p = P/cos(alpha) - q sin(alpha)/cos(alpha)"
    note: "Checked on the transformation: with P = q sin(alpha) + p cos(alpha) the right side gives back p."
    where: ["cos(alpha) != 0"]
    given: {P: {tex: 'q\sin\alpha + p\cos\alpha'}}
    lhs: {tex: '\frac{P}{\cos\alpha} - \frac{q\sin\alpha}{\cos\alpha}'}
    rhs: {tex: 'p'}
  - id: f2-from-p
    kind: identity
    text: "F2 = Pq/cos(alpha) - q^2 tan(alpha)/2 + f(P)"
    note: "Checked as dF2/dq = P/cos(alpha) - q sin(alpha)/cos(alpha); the arbitrary f(P) has no q-derivative and is left out."
    where: ["cos(alpha) != 0"]
    lhs: {tex: '\frac{\partial}{\partial q}\left(\frac{Pq}{\cos\alpha} - \frac{q^2}{2}\tan\alpha\right)'}
    rhs: {tex: '\frac{P}{\cos\alpha} - \frac{q\sin\alpha}{\cos\alpha}'}
  - id: q-new-of-q-and-p-new
    kind: identity
    text: "Q = dF2/dP: Q = q cos(alpha) - (P - q sin(alpha)) tan(alpha)"
    note: "Checked on the transformation: with P = q sin(alpha) + p cos(alpha) the right side gives q cos(alpha) - p sin(alpha)."
    where: ["cos(alpha) != 0"]
    given: {P: {tex: 'q\sin\alpha + p\cos\alpha'}}
    lhs: {tex: 'q\cos\alpha - (P - q\sin\alpha)\tan\alpha'}
    rhs: {tex: 'q\cos\alpha - p\sin\alpha'}
  - id: f2-integral
    kind: identity
    text: "F2 = qP cos(alpha) - P^2 tan(alpha)/2 + qP sin^2(alpha)/cos(alpha) + g(q)"
    note: "Checked as dF2/dP = q cos(alpha) - (P - q sin(alpha)) tan(alpha); the arbitrary g(q) has no P-derivative and is left out."
    where: ["cos(alpha) != 0"]
    lhs: {tex: '\frac{\partial}{\partial P}\left(qP\cos\alpha - \frac{P^2}{2}\tan\alpha + \frac{qP\sin^2\alpha}{\cos\alpha}\right)'}
    rhs: {tex: 'q\cos\alpha - (P - q\sin\alpha)\tan\alpha'}
  - id: f2-simplified
    kind: derivation
    text: >-
      F2 = qP cos(alpha) - P^2 tan(alpha)/2 + qP sin^2(alpha)/cos(alpha) + g(q) = qP(cos(alpha) + 1/cos(alpha) - cos(alpha)) - P^2 tan(alpha)/2 + g(q)
      = qP/cos(alpha) - P^2 tan(alpha)/2 + g(q)
    note: "The arbitrary g(q), the same in every line, is left out."
    where: ["cos(alpha) != 0"]
    steps:
      - {tex: 'qP\cos\alpha - \frac{P^2}{2}\tan\alpha + \frac{qP\sin^2\alpha}{\cos\alpha}'}
      - {tex: 'qP\left(\cos\alpha + \frac{1}{\cos\alpha} - \cos\alpha\right) - \frac{P^2}{2}\tan\alpha'}
      - {tex: '\frac{qP}{\cos\alpha} - \frac{P^2}{2}\tan\alpha'}
  - id: f2
    kind: generating-function
    text: "So therefore F2 = -(q^2 + P^2) tan(alpha)/2 + qP/cos(alpha)"
    type: F2
    F: {tex: '-\frac{(q^2 + P^2)\tan\alpha}{2} + \frac{qP}{\cos\alpha}'}
    transform: {Q: {tex: 'q\cos\alpha - p\sin\alpha'}, P: {tex: 'q\sin\alpha + p\cos\alpha'}}
    where: ["cos(alpha) != 0"]
  - id: f2-at-zero
    kind: generating-function
    text: "This works for alpha = n pi (n = 0: F2 = qP, the identity)"
    given: {alpha: 0}
    type: F2
    F: {tex: '-\frac{(q^2 + P^2)\tan\alpha}{2} + \frac{qP}{\cos\alpha}'}
    transform: {Q: {tex: 'q\cos\alpha - p\sin\alpha'}, P: {tex: 'q\sin\alpha + p\cos\alpha'}}
  - id: f2-at-pi
    kind: generating-function
    text: "This works for alpha = n pi (n = 1: F2 = -qP generates Q = -q, P = -p)"
    given: {alpha: {tex: '\pi'}}
    type: F2
    F: {tex: '-\frac{(q^2 + P^2)\tan\alpha}{2} + \frac{qP}{\cos\alpha}'}
    transform: {Q: {tex: 'q\cos\alpha - p\sin\alpha'}, P: {tex: 'q\sin\alpha + p\cos\alpha'}}
  - id: alpha-zero-q
    kind: derivation
    text: "for alpha = 0: Q = q cos 0 - p sin 0 = q"
    given: {alpha: 0}
    steps: [{tex: 'q\cos\alpha - p\sin\alpha'}, {tex: 'q\cos 0 - p\sin 0'}, {tex: 'q'}]
  - id: alpha-zero-p
    kind: derivation
    text: "for alpha = 0: P = q sin 0 - p cos 0 = p; this is just the identity transformation, or no rotation"
    given: {alpha: 0}
    steps: [{tex: 'q\sin\alpha + p\cos\alpha'}, {tex: 'q\sin 0 - p\cos 0'}, {tex: 'p'}]
    expect: false
    consequence: step
    erratum: "Sign slip in the middle: P = q sin(alpha) + p cos(alpha), so P = q sin 0 + p cos 0 = p; q sin 0 - p cos 0 is -p. The result P = p (the identity) is right."
  - id: alpha-zero-p-corrected
    kind: derivation
    text: "(corrected) for alpha = 0: P = q sin 0 + p cos 0 = p"
    corrects: alpha-zero-p
    given: {alpha: 0}
    steps: [{tex: 'q\sin\alpha + p\cos\alpha'}, {tex: 'q\sin 0 + p\cos 0'}, {tex: 'p'}]
  - id: alpha-half-pi-q
    kind: derivation
    text: "for alpha = pi/2: Q = q cos(pi/2) - p sin(pi/2) = -p"
    given: {alpha: {tex: '\frac{\pi}{2}'}}
    steps: [{tex: 'q\cos\alpha - p\sin\alpha'}, {tex: 'q\cos\frac{\pi}{2} - p\sin\frac{\pi}{2}'}, {tex: '-p'}]
  - id: alpha-half-pi-p
    kind: derivation
    text: "for alpha = pi/2: P = q sin(pi/2) - p cos(pi/2) = q, where the p's and q's have been exchanged"
    note: "The middle carries the same sign slip as at alpha = 0 (-p cos instead of +p cos), harmless here since cos(pi/2) = 0."
    given: {alpha: {tex: '\frac{\pi}{2}'}}
    steps: [{tex: 'q\sin\alpha + p\cos\alpha'}, {tex: 'q\sin\frac{\pi}{2} - p\cos\frac{\pi}{2}'}, {tex: 'q'}]
# Page: counting the page breaks (the lines that open with a space) back from the marker of page 133 puts
# the header of Homework 10, and 9.2 right under it, on page 128; the solution runs onto page 129.
unchecked:
  - text: "[F1] has a problem. It blows up, sky high, when alpha = n pi ... lets put the condition alpha != n pi"
    reason: "a statement about where F1 is singular (1/sin(alpha), cot(alpha)); F1 is checked with sin(alpha) != 0 and at alpha = pi/2"
  - text: "[F2] blows sky high for alpha = (n + 1/2) pi. So I'll put a condition on F2 that alpha != (n + 1/2) pi."
    reason: "a statement about where F2 is singular (tan(alpha), 1/cos(alpha)); F2 is checked with cos(alpha) != 0 and at alpha = n pi"
