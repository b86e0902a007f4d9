# The scripted operator's words: short corrections and approvals that the
# simulated supervisor says to the assistant. Written apart from the planner
# and its language parser, and loaded only by the scripted operator.
# Placeholders are in braces ({object}, {arm}, {d}, ...) and are filled in
# before a line is said; a seeded choice picks one template per message.
version: 1

# ---------------------------------------------------------------- task review

approve_tasks:
  - "looks good, go ahead."
  - "yes, that's the plan. Run it."
  - "fine by me, go."
  - "that works. Carry on."
  - "okay, approved."
  - "perfect, please go ahead with that."
  - "yep, do it."
  - "that's what I had in mind. Off you go."

empty_plan:
  - "there's nothing in that plan. I asked for {goal}."
  - "the list is empty. What I want is {goal}."
  - "you haven't planned anything. Please set up {goal}."
  - "no steps at all? The goal is {goal}."
  - "that plan doesn't do anything. I'd like {goal}."
  - "you came back with an empty list. Try again: {goal}."
  - "nothing to approve there. I need {goal}."

unknown_object:
  - "there's no {object} on the table."
  - "step {n} uses the {object}, but we don't have one."
  - "can't see the {object} anywhere. Use what's actually on the table."
  - "where's the {object}? There isn't one here."
  - "step {n} is wrong, there is no {object} in front of you."
  - "the {object} doesn't exist here. Stick to the cubes we have."
  - "we don't have the {object}. Take another look at the table."

unreachable:
  - "the {arm} arm can't reach the {object}. Use the {other} arm."
  - "wrong arm for the {object}. The {arm} arm won't get there."
  - "that cube is on the {other} side, so the {arm} arm can't pick up the {object}."
  - "step {n}: the {object} is out of reach for the {arm} arm."
  - "the {object} is over on the {other} side. That's not a job for the {arm} arm."
  - "step {n} won't work, the {arm} arm can't get to the {object}. Let the {other} arm take it."
  - "the {arm} arm is too far from the {object}."
  - "please have the {other} arm grab the {object}, the {arm} one can't reach it."

reach_handover_hint:
  - "and if it has to cross over, hand it across."
  - "if it needs to end up on the other side, pass it between the arms."
  - "it'll need a handover too if it's going to the other side."
  - "then hand it over if the other arm has to place it."
  - "and remember the handover if it has to cross the middle."

missing_handover:
  - "you forgot to hand it over. The {arm} arm can't put the {object} {target}."
  - "the {arm} arm can't reach {target}, so pass the {object} to the {other} arm first."
  - "you're missing a handover: the {object} has to go from the {arm} arm to the {other} arm."
  - "the {reference} is on the {other} side, out of the {arm} arm's reach. Hand the {object} over."
  - "the {arm} arm won't make it there with the {object}. Give it to the {other} arm."
  - "that placement is too far for the {arm} arm. The {object} needs to change hands first."
  - "hand the {object} across before placing it, the {arm} arm can't get it {target}."
  - "no handover? The {arm} arm can't set the {object} down over there."

not_held:
  - "step {n}: the {arm} arm isn't holding the {object}."
  - "the {arm} arm never picked up the {object}, so it can't place it."
  - "the {arm} gripper doesn't have the {object} at that point."
  - "how can the {arm} arm hand over the {object}? It never grabbed it."
  - "step {n} doesn't work, the {object} isn't in the {arm} hand."
  - "you need to pick up the {object} with the {arm} arm before that step."
  - "the {arm} arm is empty there. It doesn't have the {object}."

preference:
  - "when I say {word} I mean {meaning}. Put the {object} {want} the {reference}."
  - "by {word} I mean {meaning}, not {got}."
  - "that's not what I meant by {word}. To me it means {meaning}."
  - "for me {word} means {meaning}, so the {object} goes {want} the {reference}."
  - "not {got}: to me {word} means {meaning}."
  - "not quite. {word} means {meaning} here."
  - "sorry, I should have been clearer: {word} means {meaning}."
  - "{word} means {meaning} to me. Please redo the {object}."

wrong_relation:
  - "the {object} goes {want} the {reference}, not {got}."
  - "check the instruction: the {object} goes {want} the {reference}."
  - "no, put the {object} {want} the {reference}."
  - "that's wrong, the {object} should be {want} the {reference}."
  - "you've put the {object} in the wrong place. I want it {want} the {reference}."
  - "please place the {object} {want} the {reference} instead."
  - "not {got}. The {object} belongs {want} the {reference}."
  - "other way round: the {object} goes {want} the {reference}."

wrong_side_of_reference:
  - "wrong side of the {reference}."
  - "the {object} goes on the other side of the {reference}."
  - "other side of the {reference}, please."
  - "you've put the {object} on the opposite side of the {reference}."
  - "not that side. Put the {object} on the other side of the {reference}."
  - "the {object} is fine, just the wrong side of the {reference}."
  - "flip it: the {object} belongs on the opposite side of the {reference}, not {got}."

wrong_reference:
  - "the {object} goes {want} the {reference}, not the {got}."
  - "wrong cube. The {object} goes {want} the {reference}, not the {got}."
  - "not next to the {got}. Put the {object} {want} the {reference}."
  - "you used the {got} as the reference. It should be the {reference}: the {object} goes {want} it."
  - "the {got} has nothing to do with it. The {object} goes {want} the {reference}."
  - "close, but it's the {reference}, not the {got}. Put the {object} {want} the {reference}."
  - "it was {want} the {reference}, not the {got}. Please move the {object} again."

wrong_object:
  - "not that one. I meant the {object}, not the {got}."
  - "wrong cube, you're moving the {got}. It's the {object} that goes {want} the {reference}."
  - "leave the {got} alone and move the {object}."
  - "the {object}, not the {got}."
  - "that's the {got}. I asked for the {object}."
  - "you picked the wrong cube. The {object} should go {want} the {reference}, not the {got}."
  - "no, the {got} stays where it is. Move the {object} instead."
  - "other cube: I want the {object} moved, not the {got}."

missing_step:
  - "you left out a step: {step_verb}."
  - "what about {step}?"
  - "don't forget to {step_verb}."
  - "you still need to {step_verb}."
  - "the plan is missing {step}."
  - "there's a step missing. Please also {step_verb}."
  - "that's only part of it. I also want {step}."
  - "you skipped a step. I also asked you to {step_verb}."

# --------------------------------------------------------------- result review

approve_result:
  - "that's it, well done."
  - "perfect, that's exactly right."
  - "looks right to me. Thanks."
  - "good, that's what I wanted."
  - "great, all done."
  - "yes, that's correct."
  - "nice work, leave it like that."

off_table:
  - "the {o} fell off the table."
  - "you knocked the {o} off the table."
  - "the {o} is on the floor now."
  - "the {o} went over the edge of the table."
  - "we lost the {o}, it fell off the table."
  - "the {o} isn't on the table any more. It dropped off."

dropped:
  - "the {o} slipped out of the gripper. Pick it up again."
  - "you dropped the {o} on the way. Grab it again."
  - "the {o} fell out of the gripper, please pick it back up."
  - "you lost the {o} halfway there. Try again."
  - "the gripper let go of the {o} too early. Pick it up and try again."
  - "oops, the {o} slipped. Go get it again."

missed_on_top_table:
  - "the {o} should be on top of the {r}, but it's on the table next to it."
  - "the {o} missed the {r}. It's on the table, {where}."
  - "the {o} didn't make it onto the {r}, it's sitting on the table beside it."
  - "you put the {o} next to the {r} instead of on it. It's {where}."
  - "the {o} is on the table, not on the {r}. Stack it properly."
  - "missed: the {o} landed beside the {r}, {where}."
  - "the {o} needs to go on top of the {r}. Right now it's on the table."

missed_on_top_offset:
  - "the {o} is on the {r}, but {d} cm off centre."
  - "the {o} is on the {r} but it's {where}. Centre it."
  - "the {o} is hanging off the {r} a bit, {d} cm off."
  - "the {o} made it onto the {r}, but it's not centred. It's {where}."
  - "please centre the {o} on the {r}, it's {d} cm off."
  - "the {o} is sitting crooked on the {r}, {where}."
  - "almost: the {o} is on the {r} but not in the middle."

wrong_side:
  - "the {o} is {opp} the {r}. I wanted it {rel} it."
  - "wrong side: the {o} should be on the other side of the {r}."
  - "the {o} ended up on the opposite side of the {r}. Move it across, about {want} cm from it."
  - "the {o} should be {rel} the {r}, about {want} cm away, not {opp} it."
  - "other side of the {r}, please. The {o} is on the wrong side."
  - "you put the {o} {opp} the {r}. It goes {rel} it."
  - "the {o} belongs on the opposite side of the {r}, {want} cm away."

step_to_do:
  - "the {o} still needs to go {rel} the {r}."
  - "you haven't moved the {o} {rel} the {r} yet. It's {away} cm from where it should be."
  - "next, the {o} goes {rel} the {r}, about {want} cm away."
  - "still to do: the {o} {rel} the {r}."
  - "the {o} isn't {rel} the {r} yet. Please put it there."
  - "don't forget the {o}. It has to go {rel} the {r}, {want} cm from it."
  - "the {o} is still {away} cm off. It should be {rel} the {r}."

too_close:
  - "the {o} is too close to the {r}. It's {along} cm {rel} it, I wanted {want} cm."
  - "move the {o} a bit farther from the {r}, it should be {want} cm {rel} it."
  - "the {o} should be {want} cm {rel} the {r}. Right now it's only {along} cm."
  - "a little more room, please. The {o} is crowding the {r}, it's {rel} it but too close."
  - "the {o} is {rel} the {r}, but only {along} cm away. Make it {want} cm."
  - "too close: give the {o} some more space {rel} the {r}."
  - "push the {o} out a bit, it's too near the {r}. I want it {want} cm {rel} it."

too_far:
  - "the {o} is too far from the {r}. It's {along} cm {rel} it, I wanted {want} cm."
  - "bring the {o} a bit closer to the {r}, it should be {want} cm {rel} it."
  - "the {o} should be {want} cm {rel} the {r}. Right now it's {along} cm."
  - "the {o} is {rel} the {r}, but too far away. Make it {want} cm, not {along} cm."
  - "too far: move the {o} in closer {rel} the {r}."
  - "the {o} is a long way off. I want it {rel} the {r}, about {want} cm away."
  - "that gap is too big. The {o} should sit {want} cm {rel} the {r}."

off_line:
  - "the {o} is {rel} the {r}, but shifted sideways. It's {where}."
  - "the {o} is {rel} the {r} all right, it's just {where}."
  - "line the {o} up with the {r}. It's {rel} it but {where}."
  - "the {o} should be straight {rel} the {r}. It ended up {where}."
  - "close, the {o} is {rel} the {r} but not lined up with it."
  - "the {o} is off to one side. It should be right {rel} the {r}, it's {where}."
  - "nearly: the {o} is {rel} the {r}, but it's drifted. It's {where}."

not_on_table:
  - "the {o} should be sitting flat on the table."
  - "put the {o} down on the table, flat."
  - "the {o} isn't resting on the table. Set it down properly."
  - "the {o} needs to be flat on the table, not on top of anything."
  - "the {o} is propped up on something. It should be flat on the table."
  - "please lay the {o} flat on the table."

missed_point:
  - "the {o} missed its spot by {d} cm."
  - "the {o} isn't where it should be, it's {where}."
  - "the {o} is off its mark. It ended up {where}."
  - "not quite on target, the {o} is {d} cm off."
  - "the {o} landed in the wrong place. It's {where}."
  - "move the {o} onto its spot, it's {d} cm off."
  - "the {o} missed the target spot."

tipped:
  - "the {o} fell over."
  - "the {o} tipped over, it's {deg} degrees off upright."
  - "the {o} is lying on its side. Stand it up again."
  - "the {o} didn't stay upright. It's tilted {deg} degrees."
  - "you knocked the {o} over. Set it back upright."
  - "the {o} toppled. It's leaning {deg} degrees."

# --------------------------------------------------------------- phrase pieces

where_towards_arms:
  - "{d} cm towards the arms"
  - "{d} cm too close to the robots"
  - "{d} cm too close to the arms"
  - "{d} cm too near the robots"
  - "{d} cm too far back towards the arms"

where_away_from_arms:
  - "{d} cm away from the arms"
  - "{d} cm too far from the robots"
  - "{d} cm too far from the arms"
  - "{d} cm too far out"
  - "{d} cm too far forward, away from the arms"

where_left:
  - "{d} cm to the left"
  - "{d} cm too far left"
  - "{d} cm too far to the left"
  - "{d} cm off to the left"
  - "{d} cm left of where it should be"

where_right:
  - "{d} cm to the right"
  - "{d} cm too far right"
  - "{d} cm too far to the right"
  - "{d} cm off to the right"
  - "{d} cm right of where it should be"

relation_phrases:
  on_top:
    - "on top of"
    - "onto"
    - "on"
    - "up on"
  left_of:
    - "to the left of"
    - "left of"
    - "on the left side of"
  right_of:
    - "to the right of"
    - "right of"
    - "on the right side of"
  in_front_of:
    - "in front of"
    - "on the far side of"
    - "just beyond"
  behind:
    - "behind"
    - "on the near side of"
    - "just behind"
  at:
    - "at"
    - "right at"
    - "exactly at"

meanings:
  left_of:
    - "on its left"
    - "to its left side"
    - "to the left of it"
  right_of:
    - "on its right"
    - "to its right side"
    - "to the right of it"
  in_front_of:
    - "in front of it, farther from the arms"
    - "on the far side of it, away from the arms"
    - "beyond it, farther from the robots"
  behind:
    - "behind it, on the side nearer the arms"
    - "between it and the arms"
    - "on the near side of it, closer to the robots"
  on_top:
    - "on top of it"
    - "stacked on it"
    - "resting right on it"
