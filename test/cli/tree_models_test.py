#!/usr/bin/env python3
"""Every shipped tree carries the Groot2 model of what it uses (docs/engine.md, "Groot2").

  tree_models_test.py BT_RUN TREES_DIR

For each TREES_DIR/**/*.xml:
- it has a <TreeNodesModel>;
- every element of its <BehaviorTree>s (node types, <AdaptiveTask> and the elements inside it)
  but the built-in nodes, which Groot2 knows, has a model entry of that ID, and each of the
  element's attributes but the ones every node takes (name, _skipIf...) is a port of it;
- every <SubTree ID="X" k="..."/> has a <SubTree ID="X"> entry declaring each remapped k;
- every entry but the <SubTree> ones is the same as in `BT_RUN --plugins shipped --models`
  (kind, ports with their direction, type, default and description), so a model written by
  hand or left stale after a node or plugin changed is found.
Exit status 0 when all hold; 1, with one line per problem, otherwise. Refresh the models with
`make models` (bt_run --plugins shipped --write-models FILE...).
"""
import glob
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

# The nodes BehaviorTree.CPP 4.10 registers itself: Groot2 has their models, a tree's model
# leaves them out. Each must also be one `bt_run --models` prints (checked), so a name here
# cannot exempt a node that does not exist.
BUILTIN = {
    "AlwaysFailure", "AlwaysSuccess", "AsyncFallback", "AsyncSequence", "Delay", "Fallback", "ForceFailure",
    "ForceSuccess", "IfThenElse", "Inverter", "KeepRunningUntilFailure", "Parallel", "ParallelAll",
    "Precondition", "ReactiveFallback", "ReactiveSequence", "Repeat", "RetryUntilSuccessful", "RunOnce",
    "Script", "ScriptCondition", "Sequence", "SequenceWithMemory", "SetBlackboard", "Sleep", "SubTree",
    "Switch2", "Switch3", "Switch4", "Switch5", "Switch6", "Timeout", "UnsetBlackboard", "WhileDoElse",
}
PORT_TAGS = ("input_port", "output_port", "inout_port")
ROOT_DIR = [""]  # TREES_DIR: problems name files relative to its parent (trees/tasks/x.xml)


def is_node_attribute(name):
    """Attributes every node takes that are no ports."""
    return name in ("name", "ID") or name.startswith("_")


def entry_key(entry):
    """What must agree between a tree's entry and bt_run's: kind, ID and every port."""
    ports = []
    for p in entry:
        if p.tag not in PORT_TAGS:
            continue
        ports.append((p.tag, p.get("name"), p.get("type"), p.get("default"), " ".join((p.text or "").split())))
    return (entry.tag, entry.get("ID"), tuple(ports))


def describe_difference(tree_entry, reference):
    mine, theirs = entry_key(tree_entry), entry_key(reference)
    if mine[0] != theirs[0]:
        return "is a <%s>, bt_run --models has a <%s>" % (mine[0], theirs[0])
    mine_ports = {p[1]: p for p in mine[2]}
    their_ports = {p[1]: p for p in theirs[2]}
    missing = [n for n in their_ports if n not in mine_ports]
    extra = [n for n in mine_ports if n not in their_ports]
    changed = [n for n in mine_ports if n in their_ports and mine_ports[n] != their_ports[n]]
    parts = []
    if missing:
        parts.append("lacks port(s) %s" % ", ".join(missing))
    if extra:
        parts.append("has port(s) %s that bt_run --models does not" % ", ".join(extra))
    if changed:
        parts.append("port(s) %s differ (e.g. %s: %s, bt_run: %s)" % (
            ", ".join(changed), changed[0], mine_ports[changed[0]], their_ports[changed[0]]))
    if not parts and [p[1] for p in mine[2]] != [p[1] for p in theirs[2]]:
        parts.append("has its ports in another order")
    return "; ".join(parts) or "differs"


def reference_models(bt_run):
    out = subprocess.run([bt_run, "--plugins", "shipped", "--models"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, universal_newlines=True)
    if out.returncode != 0:
        sys.exit("tree_models_test: %s --plugins shipped --models failed (%d): %s" % (bt_run, out.returncode,
                                                                                   out.stderr.strip()))
    models = ET.fromstring(out.stdout).find("TreeNodesModel")
    return {e.get("ID"): e for e in models}


def walk(element, visit):
    visit(element)
    for child in element:
        walk(child, visit)


def check_file(path, reference, problems):
    rel = os.path.relpath(path, os.path.dirname(os.path.abspath(ROOT_DIR[0])))
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        problems.append("%s: not well-formed XML: %s" % (rel, e))
        return
    model_element = root.find("TreeNodesModel")
    if model_element is None:
        problems.append("%s: has no <TreeNodesModel>; expected one with the nodes it uses (make models)" % rel)
        return
    nodes, subtrees = {}, {}
    for entry in model_element:
        (subtrees if entry.tag == "SubTree" else nodes)[entry.get("ID")] = entry

    def ports_of(entry):
        return {p.get("name") for p in entry if p.tag in PORT_TAGS}

    def visit(e):
        if e.tag == "SubTree":
            sub_id = e.get("ID")
            entry = subtrees.get(sub_id)
            remapped = [a for a in e.attrib if not is_node_attribute(a)]
            if entry is None:
                if remapped:
                    problems.append("%s: <SubTree ID=\"%s\"> remaps %s but the model has no <SubTree ID=\"%s\">"
                                    % (rel, sub_id, ", ".join(remapped), sub_id))
                return
            for a in remapped:
                if a not in ports_of(entry):
                    problems.append("%s: <SubTree ID=\"%s\"> remaps '%s', which its model does not declare"
                                    % (rel, sub_id, a))
            return
        if e.tag in BUILTIN:
            return
        entry = nodes.get(e.tag)
        if entry is None:
            problems.append("%s: <%s> is used but the model has no entry with ID=\"%s\"" % (rel, e.tag, e.tag))
            return
        for a in e.attrib:
            if not is_node_attribute(a) and a not in ports_of(entry):
                problems.append("%s: <%s %s=...> is used but the model of %s has no port '%s'"
                                % (rel, e.tag, a, e.tag, a))

    for tree in root.findall("BehaviorTree"):
        for node in tree:
            walk(node, visit)
    # A strategy's own nodes (<name>.<Local>, registered when its task is instantiated) are known
    # only to the document: their entries are checked against its use above, not against bt_run.
    strategies = {e.get("name") for tree in root.findall("BehaviorTree") for e in tree.iter("Strategy")}
    for node_id, entry in sorted(nodes.items()):
        if "." in node_id and node_id.split(".", 1)[0] in strategies:
            continue
        ref = reference.get(node_id)
        if ref is None:
            problems.append("%s: the model has %s, which bt_run --plugins shipped --models does not know"
                            % (rel, node_id))
        elif entry_key(entry) != entry_key(ref):
            problems.append("%s: the model of %s %s" % (rel, node_id, describe_difference(entry, ref)))


def main(argv):
    if len(argv) != 3:
        sys.exit(__doc__)
    bt_run, trees_dir = argv[1], argv[2]
    ROOT_DIR[0] = trees_dir
    reference = reference_models(bt_run)
    problems = ["tree_models_test.py: built-in '%s' is not a node bt_run --models knows" % b
                for b in sorted(BUILTIN) if b not in reference and b != "SubTree"]
    files = sorted(glob.glob(os.path.join(trees_dir, "**", "*.xml"), recursive=True))
    if not files:
        problems.append("no tree files under %s" % trees_dir)
    for path in files:
        check_file(path, reference, problems)
    for p in problems:
        print(p)
    print("%d tree file(s), %d problem(s)" % (len(files), len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
