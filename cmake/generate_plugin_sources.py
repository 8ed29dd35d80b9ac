#!/usr/bin/env python3
"""Generates C++ from plugin_description.xml, the one list of the plugins adaptive_bt ships.

  generate_plugin_sources.py DESCRIPTION.xml exports LIBRARY OUT.cpp
      the pluginlib export macros of one <library> (built only with ROS)
  generate_plugin_sources.py DESCRIPTION.xml registry OUT.cpp LIBRARY...
      addShippedPlugins() and createShippedNodeLibrary() over those libraries, for tools and
      tests that run without pluginlib
  generate_plugin_sources.py DESCRIPTION.xml parameters OUT.cpp
      declareShippedPluginParameters() (each class's <parameter> elements) and
      shippedNodeLibraryNames(), which need none of the classes (bt_run --models links it
      with pluginlib as without)

Each class's header follows the project's convention: adaptive_bt::ns::CamelName is declared in
adaptive_bt/ns/camel_name.h. A library or class that breaks the convention is an error naming it.
"""
import os
import re
import sys
import xml.etree.ElementTree as ET

CATALOG_BASES = {
    "adaptive_bt::Strategy",
    "adaptive_bt::Condition",
    "adaptive_bt::StrategySelector",
    "adaptive_bt::TaskStateEstimator",
}
NODE_LIBRARY_BASE = "adaptive_bt::NodeLibrary"


def fail(message):
    sys.stderr.write("generate_plugin_sources.py: " + message + "\n")
    sys.exit(1)


def snake(name):
    s = re.sub(r"([a-z0-9])([A-Z])", r"\1_\2", name)
    s = re.sub(r"([A-Z]+)([A-Z][a-z])", r"\1_\2", s)
    return s.lower()


def header_of(cpp_type):
    parts = cpp_type.split("::")
    if len(parts) < 2 or parts[0] != "adaptive_bt":
        fail("class type '%s' is not in namespace adaptive_bt" % cpp_type)
    return "/".join(parts[:-1]) + "/" + snake(parts[-1]) + ".h"


def load(path):
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        fail("cannot read %s: %s" % (path, e))
    libraries = {}
    for lib in root.iter("library"):
        lib_path = lib.get("path", "")
        m = re.fullmatch(r"lib/lib([A-Za-z0-9_]+)", lib_path)
        if not m:
            fail("%s: <library path=\"%s\">: expected lib/lib<name>" % (path, lib_path))
        classes = []
        for cls in lib.iter("class"):
            name, cpp_type, base = cls.get("name"), cls.get("type"), cls.get("base_class_type")
            if not name or not cpp_type or not base:
                fail("%s: a <class> of %s lacks name, type or base_class_type" % (path, lib_path))
            classes.append((name, cpp_type, base))
            PARAMETERS[name] = parameters_of(cls, path)
        libraries[m.group(1)] = classes
    return libraries


# Lookup name -> [(name, type, default, description)] of each class's <parameter> elements.
PARAMETERS = {}


def parameters_of(cls, path):
    out, seen = [], set()
    for p in cls.iter("parameter"):
        name, cpp_type = p.get("name"), p.get("type")
        if not name or not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", name) or not cpp_type:
            fail("%s: class %s: a <parameter> needs a name that is an identifier and a type, found name=%r type=%r"
                 % (path, cls.get("name"), name, cpp_type))
        if name in seen or name in ("name", "type"):
            fail("%s: class %s: parameter '%s' is %s" % (path, cls.get("name"), name,
                 "declared twice" if name in seen else "the element's own attribute, not a parameter"))
        seen.add(name)
        out.append((name, cpp_type, p.get("default", ""), " ".join((p.text or "").split())))
    return out


def cpp_string(text):
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def write(out_path, text):
    try:
        with open(out_path, "r", encoding="utf-8") as f:
            if f.read() == text:
                return  # unchanged: keep the timestamp so nothing rebuilds
    except OSError:
        pass
    os.makedirs(os.path.dirname(os.path.abspath(out_path)), exist_ok=True)
    with open(out_path, "w", encoding="utf-8") as f:
        f.write(text)


def exports(libraries, library, out_path, source):
    if library not in libraries:
        fail("%s has no <library path=\"lib/lib%s\">" % (source, library))
    classes = libraries[library]
    lines = ["// Generated from %s by cmake/generate_plugin_sources.py: do not edit." % os.path.basename(source),
             "// pluginlib exports of lib%s." % library,
             "#include <pluginlib/class_list_macros.hpp>", ""]
    for header in sorted({header_of(t) for _, t, _ in classes}):
        lines.append('#include "%s"' % header)
    lines.append("")
    for name, cpp_type, base in classes:
        lines.append("PLUGINLIB_EXPORT_CLASS(%s, %s)  // %s" % (cpp_type, base, name))
    write(out_path, "\n".join(lines) + "\n")


def registry(libraries, names, out_path, source):
    catalog, node_libraries, headers = [], [], set()
    for library in names:
        if library not in libraries:
            fail("%s has no <library path=\"lib/lib%s\">" % (source, library))
        for name, cpp_type, base in libraries[library]:
            if base in CATALOG_BASES:
                catalog.append((name, cpp_type, base))
            elif base == NODE_LIBRARY_BASE:
                node_libraries.append((name, cpp_type))
            else:
                fail("class %s of lib%s has base %s, which the in-process registry does not handle"
                     % (name, library, base))
            headers.add(header_of(cpp_type))
    lines = ["// Generated from %s by cmake/generate_plugin_sources.py: do not edit." % os.path.basename(source),
             '#include "adaptive_bt/shipped_plugins.h"', '#include "adaptive_bt/shipped_plugin_parameters.h"', ""]
    for header in sorted(headers):
        lines.append('#include "%s"' % header)
    lines += ["", "namespace adaptive_bt", "{",
              "void addShippedPlugins(PluginCatalog& catalog)", "{"]
    for name, cpp_type, base in catalog:
        lines.append('  catalog.add<%s, %s>("%s");' % (base, cpp_type, name))
    lines += ["  declareShippedPluginParameters(catalog);", "}", "",
              "std::shared_ptr<NodeLibrary> createShippedNodeLibrary(const std::string& lookup_name)", "{"]
    for name, cpp_type in node_libraries:
        lines.append('  if (lookup_name == "%s")' % name)
        lines.append("    return std::make_shared<%s>();" % cpp_type)
    lines += ["  return nullptr;", "}", "",
              "std::vector<std::string> shippedPluginNames()", "{", "  return {"]
    for name, _, _ in catalog:
        lines.append('    "%s",' % name)
    for name, _ in node_libraries:
        lines.append('    "%s",' % name)
    lines += ["  };", "}", "", "}  // namespace adaptive_bt"]
    write(out_path, "\n".join(lines) + "\n")


def parameters(libraries, out_path, source):
    lines = ["// Generated from %s by cmake/generate_plugin_sources.py: do not edit." % os.path.basename(source),
             '#include "adaptive_bt/shipped_plugin_parameters.h"', "",
             "namespace adaptive_bt", "{",
             "void declareShippedPluginParameters(PluginCatalog& catalog)", "{"]
    node_libraries = []
    for library in libraries.values():
        for name, _, base in library:
            if base == NODE_LIBRARY_BASE:
                node_libraries.append(name)
            if base not in CATALOG_BASES:
                continue
            lines.append("  catalog.declareParameters(%s, {" % cpp_string(name))
            for pname, ptype, pdefault, pdescription in PARAMETERS[name]:
                lines.append("    { %s, %s, %s, %s }," % (cpp_string(pname), cpp_string(ptype), cpp_string(pdefault),
                                                          cpp_string(pdescription)))
            lines.append("  });")
    lines += ["}", "", "std::vector<std::string> shippedNodeLibraryNames()", "{", "  return {"]
    for name in node_libraries:
        lines.append("    %s," % cpp_string(name))
    lines += ["  };", "}", "", "}  // namespace adaptive_bt"]
    write(out_path, "\n".join(lines) + "\n")


def main(argv):
    if len(argv) >= 5 and argv[2] == "exports" and len(argv) == 5:
        exports(load(argv[1]), argv[3], argv[4], argv[1])
    elif len(argv) == 4 and argv[2] == "parameters":
        parameters(load(argv[1]), argv[3], argv[1])
    elif len(argv) >= 5 and argv[2] == "registry":
        registry(load(argv[1]), argv[4:], argv[3], argv[1])
    else:
        fail("usage: DESCRIPTION.xml exports LIBRARY OUT.cpp | DESCRIPTION.xml registry OUT.cpp LIBRARY... | "
             "DESCRIPTION.xml parameters OUT.cpp")


if __name__ == "__main__":
    main(sys.argv)
