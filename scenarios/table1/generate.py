#!/usr/bin/env python3
"""Writes the Table 1 instruction families (scenarios/table1/<category>/*.yaml).

The YAML files are the source of truth and are committed; this script is how they were written:
one row per family (objects, relation, the operator's hidden preferences, perturbations) and
phrase templates that give each family five linguistic variants (synonyms, word order, relative
clauses, anaphora, sequencing words). Run it from anywhere: python3 scenarios/table1/generate.py
"""
import os

HERE = os.path.dirname(os.path.abspath(__file__))

# Listed layout (world, m): x forward, y left. Trials draw their own layout from the arms' zones
# (scene.randomize draw: zones); the listed positions only say which objects are drawn, and SIDE
# gives each family's side pattern: which of its cubes share a side and which sit on opposite
# sides, whichever side each ends up on.
POS = {"red": (0.50, -0.475), "blue": (0.60, -0.40), "green": (0.70, 0.50), "purple": (0.50, 0.40)}
SIDE = {"red": "right", "blue": "right", "green": "left", "purple": "left"}
# Families marked here want an ambiguous word read against the system prompt's own convention
# ("in front of" = farther from the arms); reports count them apart.
AGAINST_CONVENTION = {"green_in_front_of_purple", "red_in_front_of_blue"}

# Relation words of an instruction -> how the goal is built. Ambiguous words take their meaning
# from the family's preferences.
WORDS = {
    "on_top": ["on top of", "onto", "on", "on top of", "onto"],
    "beside": ["beside"],
    "next_to": ["next to"],
    "in_front_of": ["in front of"],
    "behind": ["behind"],
    "left_of": ["to the left of", "on the left side of", "left of"],
    "right_of": ["to the right of", "on the right side of", "right of"],
}
VERBS_ON = ["put", "place", "set", "stack"]
VERBS_BY = ["put", "place", "move", "set"]
GERUND = {"put": "putting", "place": "placing", "set": "setting", "stack": "stacking", "move": "moving"}
PARTICIPLE = {"put": "put", "place": "placed", "set": "set", "stack": "stacked", "move": "moved"}

SINGLE = [
    "Put the {A} {P} the {B}.",
    "Pick up the {A} and place it {P} the {B}.",
    "{Pc} the {B}: that is where the {A} goes.",
    "Take the {A}, which belongs {P} the {B}, and set it there.",
    "First grab the {A}, then move it {P} the {B}.",
    "Could you move the {A} so that it ends up {P} the {B}?",
    "The {A} should go {P} the {B}.",
    "Move the {A} {P} the {B}, please.",
    "I'd like the {A} {P} the {B}, please.",
    "Grab the {A}; once you have it, put it {P} the {B}.",
]


def cap(text):
    return text[:1].upper() + text[1:]


def name(colour, block=False):
    return colour + (" block" if block else " cube")


def meaning(word, prefs):
    """The directional kind an instruction word stands for under the preferences."""
    if word == "beside":
        return prefs.get("beside", "left_of")
    if word == "next_to":
        return prefs.get("next_to", "left_of")
    if word == "in_front_of":
        return prefs.get("in_front_of", "in_front_of")
    if word == "behind":
        return {"in_front_of": "behind", "behind": "in_front_of"}[prefs.get("in_front_of", "in_front_of")]
    return word


def predicate(a, word, b, prefs):
    kind = meaning(word, prefs)
    if kind == "on_top":
        return "on_top: {object: %s_cube, reference: %s_cube, tolerance: 0.015}" % (a, b)
    d = prefs.get("next_to_distance", 0.09)
    return ("%s: {object: %s_cube, reference: %s_cube, frame: world, min: %.2f, max: %.2f, lateral_tolerance: 0.04}"
            % (kind, a, b, d - 0.035, d + 0.05))


def single_variants(index, a, word, b):
    out = []
    for k in range(5):
        template = SINGLE[(index * 3 + k * 3) % len(SINGLE)]
        syn = WORDS[word][(index + k) % len(WORDS[word])]
        block = k == 2
        text = template.format(A=name(a, block), B=name(b, block), P=syn, Pc=cap(syn))
        out.append(text)
    return out


def clause(step, index, k, i, anaphora, prev, form="imperative"):
    a, word, b = step
    verbs = VERBS_ON if word == "on_top" else VERBS_BY
    verb = verbs[(index + k + i) % len(verbs)]
    syn = WORDS[word][(index + k + i) % len(WORDS[word])]
    subject = "the " + name(a)
    reference = "the " + name(b)
    if anaphora and prev is not None:
        if a == prev[0]:
            subject = "it"
        elif b == prev[0]:
            reference = "it"
    v = {"imperative": verb, "gerund": GERUND[verb], "participle": PARTICIPLE[verb]}[form]
    return "%s %s %s %s" % (v, subject, syn, reference)


def long_variants(index, steps):
    n = len(steps)
    out = []
    joins = ["then", "after", "begin", "stepwise", "and_then", "could", "once", "relative"]
    k = 0
    for j in range(len(joins)):
        kind = joins[(index * 3 + j * 3) % len(joins)]
        if kind == "once" and n != 2:
            continue
        if len(out) == 5:
            break
        c = lambda i, ana=True, form="imperative": clause(steps[i], index, k, i, ana, steps[i - 1] if i else None, form)
        if kind == "then":
            parts = [c(i) for i in range(n)]
            text = cap(parts[0]) + "".join(
                (", and finally " if (i == n - 1 and n > 2) else ", then ") + parts[i] for i in range(1, n)) + "."
        elif kind == "after":
            words = ["First", "After that,", "Finally,"] if n > 2 else ["First", "After that,"]
            text = " ".join("%s %s." % (words[i] if i < len(words) else "Then", c(i, False)) for i in range(n))
        elif kind == "begin":
            text = "Begin by " + c(0, form="gerund") + "".join(
                ("; when that is done, " if i == 1 else "; last, ") + c(i) for i in range(1, n)) + "."
        elif kind == "stepwise":
            ordinals = ["one", "two", "three", "four"]
            text = " ".join("Step %s: %s." % (ordinals[i], c(i, False)) for i in range(n))
        elif kind == "and_then":
            text = cap(c(0)) + "".join(" and then " + c(i) for i in range(1, n)) + "."
        elif kind == "could":
            text = "Could you " + c(0) + "".join(" and afterwards " + c(i) for i in range(1, n)) + "?"
        elif kind == "once":
            text = cap(c(1, False)) + " once you have " + c(0, form="participle") + "."
        else:  # a relative clause on the first object
            a, word, b = steps[0]
            first = "Take the %s, which is the one to move first, and %s" % (
                name(a), clause(steps[0], index, k, 0, False, None).split(" ", 1)[0])
            syn = WORDS[word][(index + k) % len(WORDS[word])]
            text = first + " it %s the %s; then " % (syn, name(b)) + "; then ".join(c(i) for i in range(1, n)) + "."
        if text not in out:
            out.append(text)
        k += 1
    assert len(out) == 5, (index, steps, out)
    return out


def yaml_prefs(prefs, fam):
    prefs = dict(prefs)
    if fam in AGAINST_CONVENTION:
        prefs["against_convention"] = "true"
    if not prefs:
        return ""
    body = ", ".join("%s: %s" % (k, v) for k, v in prefs.items())
    return "preferences: {%s}\n" % body


SCENE = """scene:
  camera: {width: 640, height: 360}
  objects:
    red_cube: {position: [0.50, -0.475]}
    blue_cube: {position: [0.60, -0.40]}
    green_cube: {position: [0.70, 0.50]}
    purple_cube: {position: [0.50, 0.40]}
%s  randomize:
    draw: zones
    min_separation: 0.09
%s"""


def sides(steps):
    """The side pattern of a family's cubes: same_side / opposite_sides pairs (YAML lines)."""
    cubes = []
    for a, _, b in steps:
        for c in (a, b):
            if c not in cubes:
                cubes.append(c)
    same, opposite = [], []
    for i in range(len(cubes)):
        for j in range(i + 1, len(cubes)):
            pair = "[%s_cube, %s_cube]" % (cubes[i], cubes[j])
            (same if SIDE[cubes[i]] == SIDE[cubes[j]] else opposite).append(pair)
    text = ""
    if same:
        text += "    same_side: [%s]\n" % ", ".join(same)
    if opposite:
        text += "    opposite_sides: [%s]\n" % ", ".join(opposite)
    return text
DISTRACTORS = """    beer_can: {position: [0.85, 0.0]}
    gear: {position: [0.85, 0.15], yaw: 0.3}
"""


def moved_objects(steps):
    return [s[0] for s in steps]


def write(category, index, fam, steps, prefs, note, slip=None, distractors=False, final=None):
    name_ = "%s_%02d_%s" % ({"single_arm": "sa", "cross_arm": "ca", "long_horizon": "lh"}[category], index + 1, fam)
    if category == "long_horizon":
        variants = long_variants(index, steps)
    else:
        a, word, b = steps[0]
        variants = single_variants(index, a, word, b)
        if distractors:
            tails = [" Leave the beer can and the gear alone.", " Do not touch the beer can.",
                     " Keep clear of the gear.", " The beer can stays where it is.", " Mind the gear and the beer can."]
            variants = [v + tails[i] for i, v in enumerate(variants)]
    goal = list(final) if final else [predicate(a, w, b, prefs) for (a, w, b) in steps[-1:]]
    if final is None and category == "long_horizon":
        goal = [predicate(a, w, b, prefs) for (a, w, b) in steps[-1:]]
    moved = []
    for a, w, b in steps:
        if a not in moved:
            moved.append(a)
    # Keep the moved objects that should rest on the table there. (No upright for cubes: a handover
    # turns a cube onto another face, which is as good a resting pose for a cube.)
    supports = set()
    for g in goal:
        if g.startswith("on_top"):
            supports.add(g.split("object: ")[1].split("_cube")[0])
        if g.startswith("stacked"):
            for o in g.split("[")[1].split("]")[0].split(", ")[1:]:
                supports.add(o.replace("_cube", ""))
    for a in moved:
        if a not in supports:
            goal.append("on_table: {object: %s_cube}" % a)
    if distractors:
        goal += ["on_table: {object: beer_can}", "upright: {object: beer_can, tolerance_deg: 10}", "on_table: {object: gear}"]
    text = "# Table 1, %s: %s\n" % (category, note)
    text += "name: %s\ncategory: %s\nfamily: %s\n" % (name_, category, fam)
    text += "description: \"%s\"\n" % variants[0]
    text += yaml_prefs(prefs, fam)
    text += "instructions:\n" + "".join('  - "%s"\n' % v for v in variants)
    text += SCENE % (DISTRACTORS if distractors else "", sides(steps) + ("" if distractors else "    distractors: 0.25\n"))
    if category == "long_horizon":
        text += "steps:\n" + "".join("  - %s\n" % predicate(a, w, b, prefs) for (a, w, b) in steps)
    text += "goal:\n" + "".join("  - %s\n" % g for g in goal)
    if slip:
        # Single arm: during the carry to the target (pose 4). With a handover: during the lift
        # (pose 3), so that the cube falls back where its own arm still reaches it.
        pose = 4 if category == "single_arm" else 3
        text += ("perturbations:\n  - slip: {object: %s_cube, during_pose: %d, mode: loosen, opening: 0.6, duration: 0.3}\n"
                 % (slip, pose))
    text += "step_cap: %d\n" % (20 + 10 * (len(steps) - 1))
    d = os.path.join(HERE, category)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name_ + ".yaml"), "w") as f:
        f.write(text)


L, R, F, B = "left_of", "right_of", "in_front_of", "behind"

SINGLE_ARM = [
    ("red_on_blue", [("red", "on_top", "blue")], {}, "stack with one arm"),
    ("blue_on_red", [("blue", "on_top", "red")], {}, "stack with one arm"),
    ("green_on_purple", [("green", "on_top", "purple")], {}, "stack with one arm"),
    ("purple_on_green", [("purple", "on_top", "green")], {}, "stack with one arm"),
    ("red_beside_blue", [("red", "beside", "blue")], {"beside": L}, "'beside' means left of to this operator"),
    ("green_beside_purple", [("green", "beside", "purple")], {"beside": R}, "'beside' means right of to this operator"),
    ("red_next_to_blue", [("red", "next_to", "blue")], {"next_to": R, "next_to_distance": 0.08}, "'next to' means 8 cm to the right"),
    ("purple_next_to_green", [("purple", "next_to", "green")], {"next_to": R, "next_to_distance": 0.09}, "'next to' means 9 cm to the right"),
    ("blue_in_front_of_red", [("blue", "in_front_of", "red")], {"in_front_of": F}, "'in front of' means farther from the arms"),
    ("green_in_front_of_purple", [("green", "in_front_of", "purple")], {"in_front_of": B}, "'in front of' means toward the arms"),
    ("red_behind_blue", [("red", "behind", "blue")], {}, "explicit 'behind' (toward the arms)"),
    ("green_left_of_purple", [("green", "left_of", "purple")], {}, "explicit left of"),
    ("blue_left_of_red", [("blue", "left_of", "red")], {}, "explicit left of"),
    ("purple_right_of_green", [("purple", "right_of", "green")], {}, "explicit right of"),
    ("purple_behind_green", [("purple", "behind", "green")], {}, "explicit behind"),
    ("blue_beside_red", [("blue", "beside", "red")], {"beside": L}, "'beside' means left of"),
    ("red_on_blue_distractors", [("red", "on_top", "blue")], {}, "stack next to distractors that must stay put"),
    ("green_on_purple_slip", [("green", "on_top", "purple")], {}, "the green cube slips during transport"),
    ("blue_on_red_slip", [("blue", "on_top", "red")], {}, "the blue cube slips during transport"),
    ("blue_next_to_red", [("blue", "next_to", "red")], {"next_to": F}, "'next to' means farther from the arms"),
    ("purple_beside_green", [("purple", "beside", "green")], {"beside": B}, "'beside' means toward the arms"),
    ("red_in_front_of_blue", [("red", "in_front_of", "blue")], {"in_front_of": B}, "'in front of' means toward the arms"),
    ("red_right_of_blue", [("red", "right_of", "blue")], {}, "explicit right of"),
]

CROSS_ARM = [
    ("red_on_purple", [("red", "on_top", "purple")], {}, "one arm hands the red cube to the other"),
    ("red_on_green", [("red", "on_top", "green")], {}, "a handover"),
    ("blue_on_purple", [("blue", "on_top", "purple")], {}, "a handover"),
    ("blue_on_green", [("blue", "on_top", "green")], {}, "a handover"),
    ("green_on_red", [("green", "on_top", "red")], {}, "a handover"),
    ("green_on_blue", [("green", "on_top", "blue")], {}, "a handover"),
    ("purple_on_red", [("purple", "on_top", "red")], {}, "a handover"),
    ("purple_on_blue", [("purple", "on_top", "blue")], {}, "a handover"),
    ("red_beside_purple", [("red", "beside", "purple")], {"beside": L}, "handover; 'beside' means left of"),
    ("blue_beside_green", [("blue", "beside", "green")], {"beside": R}, "handover; 'beside' means right of"),
    ("green_beside_blue", [("green", "beside", "blue")], {"beside": L}, "handover; 'beside' means left of"),
    ("purple_beside_red", [("purple", "beside", "red")], {"beside": L}, "handover; 'beside' means left of"),
    ("red_next_to_green", [("red", "next_to", "green")], {"next_to": B}, "handover; 'next to' means toward the arms"),
    ("green_next_to_red", [("green", "next_to", "red")], {"next_to": L, "next_to_distance": 0.09}, "handover; 'next to' means left of"),
    ("blue_in_front_of_purple", [("blue", "in_front_of", "purple")], {"in_front_of": F}, "handover; 'in front of' means farther out"),
    ("purple_in_front_of_blue", [("purple", "in_front_of", "blue")], {"in_front_of": F}, "handover; 'in front of' means farther out"),
    ("red_left_of_purple", [("red", "left_of", "purple")], {}, "handover; explicit left of"),
    ("green_right_of_blue", [("green", "right_of", "blue")], {}, "handover; explicit right of"),
    ("red_right_of_green", [("red", "right_of", "green")], {}, "handover; explicit right of"),
    ("blue_on_purple_slip", [("blue", "on_top", "purple")], {}, "handover; the blue cube slips on the way"),
    ("green_on_red_distractors", [("green", "on_top", "red")], {}, "handover past distractors"),
    ("purple_left_of_blue", [("purple", "left_of", "blue")], {}, "handover; explicit left of"),
]

STK = "stacked: {objects: [%s], tolerance: 0.015}"


def stack(*colours):
    return STK % ", ".join(c + "_cube" for c in colours)


LONG_HORIZON = [
    ("green_on_blue_then_left_of_purple", [("green", "on_top", "blue"), ("green", "left_of", "purple")], {}, None,
     "the paper's example: stack via a handover, then move it back beside purple"),
    ("red_on_blue_then_green_on_red", [("red", "on_top", "blue"), ("green", "on_top", "red")], {}, [stack("blue", "red", "green")],
     "a tower; the second step places on where the first left red"),
    ("red_beside_blue_then_green_on_red", [("red", "beside", "blue"), ("green", "on_top", "red")], {"beside": L}, "both",
     "'beside' means left of; green goes where red ended"),
    ("green_on_purple_then_red_on_green", [("green", "on_top", "purple"), ("red", "on_top", "green")], {}, [stack("purple", "green", "red")],
     "a tower on one side"),
    ("purple_on_green_then_blue_on_purple", [("purple", "on_top", "green"), ("blue", "on_top", "purple")], {}, [stack("green", "purple", "blue")],
     "a tower on one side"),
    ("red_on_purple_then_next_to_blue", [("red", "on_top", "purple"), ("red", "next_to", "blue")], {"next_to": R}, None,
     "two handovers; 'next to' means right of"),
    ("blue_on_red_then_right_of_green", [("blue", "on_top", "red"), ("blue", "right_of", "green")], {}, None,
     "the second step starts from the top of red"),
    ("green_on_blue_then_purple_on_green", [("green", "on_top", "blue"), ("purple", "on_top", "green")], {}, [stack("blue", "green", "purple")],
     "two handovers, a tower"),
    ("red_left_of_blue_then_blue_on_red", [("red", "left_of", "blue"), ("blue", "on_top", "red")], {}, "last",
     "blue goes onto red where the first step left it"),
    ("purple_beside_green_then_red_on_purple", [("purple", "beside", "green"), ("red", "on_top", "purple")], {"beside": R}, "both",
     "'beside' means right of; then a handover onto purple"),
    ("red_on_purple_then_blue_on_red", [("red", "on_top", "purple"), ("blue", "on_top", "red")], {}, [stack("purple", "red", "blue")],
     "two handovers"),
    ("green_in_front_of_purple_then_blue_on_green", [("green", "in_front_of", "purple"), ("blue", "on_top", "green")], {"in_front_of": F}, "both",
     "'in front of' means farther out; then a handover"),
    ("blue_next_to_red_then_green_on_blue", [("blue", "next_to", "red"), ("green", "on_top", "blue")], {"next_to": F}, "both",
     "'next to' means farther out; then a handover"),
    ("green_on_blue_then_beside_purple", [("green", "on_top", "blue"), ("green", "beside", "purple")], {"beside": L}, None,
     "two handovers; 'beside' means left of"),
    ("blue_on_red_then_purple_behind_green", [("blue", "on_top", "red"), ("purple", "behind", "green")], {}, "both",
     "two single-arm steps, one per side"),
    ("red_right_of_blue_then_purple_on_red", [("red", "right_of", "blue"), ("purple", "on_top", "red")], {}, "both",
     "purple goes where red ended, via a handover"),
    ("purple_on_red_then_in_front_of_blue", [("purple", "on_top", "red"), ("purple", "in_front_of", "blue")], {}, None,
     "handover, then a move from the top of red; slip during the first transport"),
    ("red_on_blue_green_on_purple_then_red_left_of_blue", [("red", "on_top", "blue"), ("green", "on_top", "purple"), ("red", "left_of", "blue")], {}, "all",
     "three steps; the third undoes the first"),
    ("green_on_blue_then_red_on_purple", [("green", "on_top", "blue"), ("red", "on_top", "purple")], {}, "both",
     "two crossing handovers"),
    ("blue_on_red_then_purple_on_green", [("blue", "on_top", "red"), ("purple", "on_top", "green")], {}, "both",
     "one stack per side"),
    ("red_next_to_purple_then_green_on_red", [("red", "next_to", "purple"), ("green", "on_top", "red")], {"next_to": F}, "both",
     "'next to' means farther out; green goes onto red"),
    ("green_on_blue_then_behind_purple", [("green", "on_top", "blue"), ("green", "behind", "purple")], {}, None,
     "two handovers; slip during the first transport"),
]

SLIPS_LONG = {"purple_on_red_then_in_front_of_blue": "purple", "green_on_blue_then_behind_purple": "green"}


def main():
    for category, rows in (("single_arm", SINGLE_ARM), ("cross_arm", CROSS_ARM)):
        d = os.path.join(HERE, category)
        os.makedirs(d, exist_ok=True)
        for f in os.listdir(d):
            if f.endswith(".yaml"):
                os.remove(os.path.join(d, f))
        for i, (fam, steps, prefs, note) in enumerate(rows):
            slip = steps[0][0] if fam.endswith("_slip") else None
            write(category, i, fam, steps, prefs, note, slip=slip, distractors=fam.endswith("_distractors"))
    d = os.path.join(HERE, "long_horizon")
    os.makedirs(d, exist_ok=True)
    for f in os.listdir(d):
        if f.endswith(".yaml"):
            os.remove(os.path.join(d, f))
    for i, (fam, steps, prefs, final, note) in enumerate(LONG_HORIZON):
        if final == "both":
            goal = [predicate(a, w, b, prefs) for (a, w, b) in steps]
        elif final == "all":
            goal = [predicate(a, w, b, prefs) for (a, w, b) in steps[1:]]
        elif final == "last" or final is None:
            goal = [predicate(a, w, b, prefs) for (a, w, b) in steps[-1:]]
        else:
            goal = final
        write("long_horizon", i, fam, steps, prefs, note, slip=SLIPS_LONG.get(fam), final=goal)


if __name__ == "__main__":
    main()
