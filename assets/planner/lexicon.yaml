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
  ruby: red
  cherry: red
  vermilion: red
  navy: blue
  azure: blue
  cobalt: blue
  sapphire: blue
  cerulean: blue
  sky blue: blue
  royal blue: blue
  lime: green
  emerald: green
  jade: green
  forest green: green
  olive: green
  mint: green
  lavender: purple
  amethyst: purple
  plum: purple
  purple coloured: purple
  green coloured: green
  blue coloured: blue
  red coloured: red
  cans: can
  tin: can
  gears: gear
  cog: gear
  cogs: gear
  cannot: can't
  # "right" that is no direction
  right now: now
  right away: now
  all right: ok
  alright: ok
  that's right: that is correct
  right there: there
  right here: here
  why don't you: please
  don't forget to: remember to
  do not forget to: remember to
  make sure to: please
  make sure you: please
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
         go, nudge, scoot, budge, shove]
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
             before anything else, first of all, to begin with, first things first,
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
  left: [left arm, left gripper, left robot, left manipulator, arm 1, left ur5e, left one arm, arm on the left,
         left hand arm]
  right: [right arm, right gripper, right robot, right manipulator, arm 0, right ur5e, arm on the right,
          right hand arm]
  other: [other arm, other hand, other gripper, other robot, second arm, opposite arm]

# Modal verbs that are not the can noun: "can" (or "could") first in a sentence or before one of
# the followers ("can the purple one be placed on the red one?", "could you ...").
modals: [can, could]
modal_followers: [you, i, we, the, it, this, that, a, your, they, one, someone]
# A clause of an instruction negated before its verb asks for nothing ("don't drop it", "without
# disturbing the others", "never mind the gear"); words ending in n't count too.
instruction_negations: [not, never, without, no need, never mind, do not]

# Reading of the feedback: preference statements ("by beside I mean on its left"), reach
# complaints ("the right arm can't reach ..."), handover requests, negation, what a clause says
# now is (a state) against what should be (a desire), offsets, distances, wrong objects and steps
# still to do.
feedback:
  preference_markers: [i mean, i meant, means, meant, mean, stands for, refers to, is to be read as,
                       should be read as, to me is, i always want, i prefer, i like, in my book is]
  direction_words:
    left_of: [left, left hand side, left side, plus y, positive y]
    right_of: [right, right hand side, right side, minus y, negative y]
    in_front_of: [front, farther, further, forward, away from the arms, away from the robots, far side, in front, ahead,
                  farther from the arms, farther from the robots, farther from the robot, beyond it, further out,
                  further from the arms, away from the robot]
    behind: [behind, back, closer to the arms, closer to the robots, closer to the robot, closer to the robot arms,
             nearer the arms, nearer the robots, nearer to the arms, nearer to the robots, nearer to the robot, near side,
             toward the arms, towards the arms, towards the robot, rear, between it and the arms,
             between the cube and the arms, between them and the arms, in between it and the arms, closer to you,
             towards you, nearer the robot]
    on_top: [on top, top, stacked, on it, stacked on it, resting right on it]
  reach_complaints: [can't reach, out of reach, too far for, beyond the reach of, not reachable by, can't get to,
                     can't get there, can't get anywhere near, too short for, can't be able to, can't pick,
                     can't grab, can't take, can't make it, out of range, too far away for, is too short,
                     beyond the reach, can't use that arm, out of its reach, workspace, never get, no way,
                     can't get at, too far away, isn't reachable, not reachable, unreachable, out of bounds]
  handover_requests: [hand it over, hand over, handover, hand off, hand-off, pass it, pass it over, hand the,
                      use a handover, hand-over, hand it across, pass the, give it to the other, change hands,
                      handed over, passed over, between the arms, transfer it to the other, to the other arm first,
                      pass it across, hand across, swap hands, pass it between, between the grippers, transfer it]
  negations: [not, never, instead of, rather than, anywhere but, avoid, off limits, keep it off, no longer]
  arm_requests: [use, using, with, should, let, instead, have, must, take it with, switch to, try, for this one,
                 please, by the, for it, do it with, is for, grab it with, pick it up with, rather]
  distance_words: [within, at most, no more than, up to, closer than, less than]
  drop_words: [dropped, fell, slipped, lost, knocked, tumbled, slid, fallen, let go, didn't hold, drop, regrasp,
               pick it up again, grab it again, pick it back up, came loose, slipped out, toppled, fell out]
  units: {cm: 0.01, centimetre: 0.01, centimetres: 0.01, centimeter: 0.01, centimeters: 0.01,
          mm: 0.001, millimetre: 0.001, millimetres: 0.001, millimeter: 0.001, millimeters: 0.001,
          m: 1.0, metre: 1.0, metres: 1.0, meter: 1.0, meters: 1.0}
  # Where an object is (a description) or should move (an imperative): the unit shift of each
  # direction in the frame axes (x away from the arms, y to the left).
  offsets:
    left: {shift: [0.0, 1.0], phrases: [left, to the left, leftward, leftwards]}
    right: {shift: [0.0, -1.0], phrases: [right, to the right, rightward, rightwards]}
    towards_arms:
      shift: [-1.0, 0.0]
      phrases: [towards the arms, toward the arms, closer to the arms, close to the arms, near the arms, nearer the arms,
                too close, too near, towards the robots, toward the robots, closer to the robots, near the robots,
                too close to the robots, towards the robot, toward the robot, closer to the robot, near the robot,
                towards you, toward you, closer to you, back, backward, backwards, behind, nearer, closer in]
    away_from_arms:
      shift: [1.0, 0.0]
      phrases: [away from the arms, away from the robots, away from the robot, far from the arms, far from the robots,
                far from the robot, from the arms, from the robots, from the robot, farther, further, forward, forwards,
                out, far out, front, far side, outward]
  # "N cm too far left" means the result is N cm left of the target: move the target the other way.
  overshoot_words: [too far, too much, past, beyond, over, overshot, overshoot]
  shortfall_words: [short of, short, not far enough, too little, shy of, didn't go far enough, all the way, too early,
                    stopped early, before the target, before reaching, came up short, halted, before the spot,
                    early]
  # (Verbs are stemmed before these are matched: "placed" reads "place", "puts" reads "put".)
  state_markers: ["'s", is, are, was, were, sits, sit, sitting, ended up, end up, landed, land, now, currently,
                  you put, you place, you've put, you've place, you set, you move, you've move, the plan put,
                  the plan place, the plan move, the plan set, the plan has, you have it, lies, is lying, you drop,
                  it end up]
  desire_markers: [should, must, need, needs, has to, have to, want, wanted, wish, meant, asked for, supposed to,
                   belongs, goes, go, please, instead, rather, i'd like, i would like, make it, ought to, i said,
                   i asked, needed, i'd prefer]
  flip_phrases: [other side, opposite side, flip, the other one, wrong side, other way round, the other way, swap sides,
                 switch sides, mirror it, opposite way, reverse it, other way around, flipped]
  wrong_object_cues: [wrong cube, wrong one, wrong object, wrong colour, wrong color, not that one, other cube,
                      i meant, i wanted, i asked for, should have been, supposed to move, isn't the one, not the one,
                      the one i meant, not this one, by mistake, meant to be, it was meant]
  wrong_doings: [you moved, you picked, you grabbed, you took, you've moved, you used, you've picked, you've taken,
                 that's the, that is the, you're moving, you are moving]
  post_negations: [off limits, not allowed, is forbidden, is out, no good, is wrong, isn't allowed]
  missing_step_cues: [still, yet, forgot, forget, skipped, skip, missing, missed, one more, what about, haven't,
                      hasn't, didn't, too, also, supposed to, last step, left out, not done, remains, remaining,
                      isn't done, next step, another step, remember to, don't forget]
  distance_cues: [apart, between, centre, center, centres, centers, distance, gap, space, away from the, make it,
                  spacing, centre to centre, from centre to centre, separation, away from it, from each other]
  arm_complaints: [too far from, is too short, not a job for, too far away, can't do it, too far for it]
  arm_references: [that arm, this arm, the arm you picked, the arm you chose, wrong arm, that gripper, the arm you used,
                   the arm you selected, that robot, the same arm, that hand]
  imperative_leads: [please, just, now, and, then, no, ok, okay, so, also, instead, simply, could you, can you,
                     would you, remember to]
