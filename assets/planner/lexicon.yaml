# Lexicon of the reference planner (kecra_planner). All of its vocabulary lives here; the C++
# code knows only the categories below. Phrases are lower case, words separated by single
# spaces; the longest phrase wins where several match at one position. See
# docs/reference-planner.md for the grammar that uses these categories.
version: 1

# Words replaced before parsing (plural and spelling variants, contractions).
synonyms:
  cubes: cube
  block: cube
  blocks: cube
  box: cube
  boxes: cube
  brick: cube
  bricks: cube
  square: cube
  squares: cube
  cuboid: cube
  piece: cube
  colour: color
  grey: gray
  violet: purple
  lilac: purple
  mauve: purple
  magenta: purple
  crimson: red
  scarlet: red
  navy: blue
  azure: blue
  lime: green
  emerald: green
  cans: can
  tin: can
  gears: gear
  cog: gear
  cogs: gear
  cannot: can't
  "can not": can't
  "won't": can't
  "couldn't": can't
  "doesn't": can't
  "isn't able to": can't
  "is unable to": can't
  "unable to": can't
  "is not able to": can't
  lefthand: left
  left hand side: left side
  right hand side: right side
  left hand: left arm
  right hand: right arm
  righthand: right
  leftmost: left
  rightmost: right

# Colour words; an object's colour is the colour word in its environment name.
colours: [red, blue, green, purple, yellow, orange, pink, black, white, gray, brown, cyan]

# Object nouns: the noun class and its words (after synonyms). An environment name such as
# "beer can" belongs to the class whose word it contains.
nouns:
  cube: [cube, one]
  can: [can, beer can, soda can, cylinder, bottle]
  gear: [gear, wheel]

# Pronouns and phrases that refer back to the object of the previous clause.
anaphora: [it, that, this, them, the same cube, the same one, that one, this one, that cube, this cube, the cube, the object]

# Verbs: each maps to an action of the task format. `move` takes an object and a relation phrase;
# `stack` is a move whose relation is on_top when the clause names none.
verbs:
  move: [put, place, set, move, bring, carry, transfer, position, relocate, shift, deposit, lay,
         drop, rest, lower, slide, get, leave, plant, sit, stand, park, pop, drag, push, arrange,
         go]
  stack: [stack, pile, heap, mount, balance, perch, tower, build]
  pick: [pick up, pick, grab, grasp, take, lift, collect, fetch, seize, hold, raise, retrieve]
  handover: [hand over, hand, pass, give, handover, hand off, transfer over]
  release: [release, let go of, let go, open the gripper, drop off]
  ready: [go home, return to ready, go to ready, return home, retract, go back]

# Spatial phrases. `readings` lists the relations a phrase can mean; a phrase with several
# readings is ambiguous and is resolved by a stated preference, an example, or a seeded choice.
# `group` names the word for preferences ("by beside I mean ..."), shared by its synonyms.
relations:
  - group: on top
    readings: [on_top]
    phrases: [on top of, on the top of, onto, on to, on, atop, upon, over, above, on top, over the top of,
              stacked on, stacked onto, resting on, sitting on, on the top face of]
  - group: left
    readings: [left_of]
    phrases: [to the left of, left of, on the left of, on the left side of, to the left side of,
              at the left of, at the left side of, on the left hand side of, to the left hand side of, leftward of]
  - group: right
    readings: [right_of]
    phrases: [to the right of, right of, on the right of, on the right side of, to the right side of,
              at the right of, at the right side of, on the right hand side of, to the right hand side of, rightward of]
  - group: in front
    readings: [in_front_of]
    phrases: [in front of, ahead of, in the front of, to the front of, at the front of, past, beyond, further out than, farther than]
  - group: behind
    readings: [behind]
    phrases: [behind, in back of, at the back of, to the back of, at the rear of, to the rear of, back of]
  - group: beside
    readings: [left_of, right_of]
    phrases: [beside, besides, alongside, by the side of, at the side of, to the side of, on the side of, side by side with, flanking]
  - group: next to
    readings: [left_of, right_of, in_front_of, behind]
    phrases: [next to, adjacent to, neighbouring, neighboring, abutting, touching]
  - group: near
    readings: [left_of, right_of, in_front_of, behind]
    phrases: [near, near to, close to, nearby, by, around, not far from, close by, in the vicinity of, close beside]
  - group: at
    readings: [at]
    phrases: [at the position of, in the place of, in place of, at the spot of]

# Words that mark a new clause (a new step); they are dropped. A clause starting with one of
# `before` is moved after the clause that follows it ("before X, do Y" = Y then X).
sequencing: [then, and then, after that, afterwards, afterward, next, finally, lastly, last, subsequently,
             once done, when done, once that is done, when that is done, after which, followed by,
             and, first, firstly, second, secondly, third, thirdly, to start, to begin, begin by,
             start by, step one, step two, step three, also, plus, now]
before: [before, prior to]
# A clause starting with one of `after` (not first in the instruction) is moved before the
# clause that precedes it ("do Y after X" = X then Y).
after: [after, once, as soon as, having]
# Inflections stripped from a word that is not in the lexicon when the stem is a verb
# ("stacking" -> "stack", "placed" -> "place", "putting" -> "put").
verb_suffixes: [ing, ed, es, s]
clause_breaks: [",", ".", ";", ":", "!", "?"]

# Arm phrases; `other` means the arm that did not act in the previous clause.
arms:
  left: [left arm, left gripper, left robot, left manipulator, arm 1, left ur5e, left one arm]
  right: [right arm, right gripper, right robot, right manipulator, arm 0, right ur5e]
  other: [other arm, other hand, other gripper, other robot, second arm, opposite arm]

# Reading of the feedback: preference statements ("by beside I mean on its left"), reach
# complaints ("the right arm can't reach ..."), handover requests, negation.
feedback:
  preference_markers: [i mean, i meant, means, meant, mean, stands for, refers to, is to be read as,
                       should be read as, to me is, i always want, i prefer, i want, i like]
  direction_words:
    left_of: [left, left hand side, left side, plus y, positive y]
    right_of: [right, right hand side, right side, minus y, negative y]
    in_front_of: [front, farther, further, forward, away from the arms, far side, in front, ahead]
    behind: [behind, back, closer to the arms, nearer the arms, near side, toward the arms, towards the arms, rear]
    on_top: [on top, top, stacked, on it]
  reach_complaints: [can't reach, out of reach, too far for, beyond the reach of, not reachable by, can't get to]
  handover_requests: [hand it over, hand over, handover, hand off, pass it, pass it over, hand the, use a handover, hand-over]
  negations: [not, "n't", never, wrong, instead of, rather than, "can't"]
  arm_requests: [use, using, with, should, let, instead, have, must, take it with]
  distance_words: [within, at most, no more than, up to, closer than, less than]
  drop_words: [dropped, fell, slipped, lost, knocked]
  units: {cm: 0.01, centimetre: 0.01, centimetres: 0.01, centimeter: 0.01, centimeters: 0.01,
          mm: 0.001, millimetre: 0.001, millimetres: 0.001, m: 1.0, metre: 1.0, metres: 1.0, meter: 1.0, meters: 1.0}
  offset_directions:
    left: [0.0, 1.0]
    right: [0.0, -1.0]
    front: [1.0, 0.0]
    forward: [1.0, 0.0]
    far: [1.0, 0.0]
    back: [-1.0, 0.0]
    behind: [-1.0, 0.0]
    near: [-1.0, 0.0]
    towards: [-1.0, 0.0]
    toward: [-1.0, 0.0]
    away: [1.0, 0.0]
    out: [1.0, 0.0]
  # "N cm too far left" means the result is N cm left of the target: move the target the other way.
  overshoot_words: [too far, too much, past, beyond, over]
  shortfall_words: [short of, short, not far enough, too little, before]
