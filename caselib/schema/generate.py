#!/usr/bin/env python3
"""What case.proto declares of each case field (its type, its comment, and its (sph.v1.rule): unit,
default, range), written three ways:

  --schema OUT.json  the JSON Schema of case files (draft-07). Editors that read JSON Schema (VS
                     Code's YAML extension, IntelliJ, vim's coc-yaml) complete and check case
                     files with it.
  --cpp OUT.hpp      the defaults as C++ constants, for the engine's configuration
                     (core/include/sph/model/case_defaults.hpp) and the case's translation to it.
  --docs OUT.md      the field reference, docs/case-fields.md.

    generate.py DESCRIPTOR_SET [--schema OUT.json] [--cpp OUT.hpp] [--docs OUT.md]

DESCRIPTOR_SET: protoc --include_source_info --include_imports output for sph/v1/case.proto.
The build writes all three; the test generated.up_to_date fails when a committed copy differs.
"""
import argparse
import json
import re

from google.protobuf import descriptor_pb2, descriptor_pool, message_factory

FDP = descriptor_pb2.FieldDescriptorProto
SCALARS = {
    FDP.TYPE_DOUBLE: {"type": "number"},
    FDP.TYPE_FLOAT: {"type": "number"},
    FDP.TYPE_INT32: {"type": "integer"},
    FDP.TYPE_INT64: {"type": "integer"},
    FDP.TYPE_UINT32: {"type": "integer", "minimum": 0},
    FDP.TYPE_UINT64: {"type": "integer", "minimum": 0},
    FDP.TYPE_SINT32: {"type": "integer"},
    FDP.TYPE_SINT64: {"type": "integer"},
    FDP.TYPE_BOOL: {"type": "boolean"},
    FDP.TYPE_STRING: {"type": "string"},
}
INTEGERS = {FDP.TYPE_INT32, FDP.TYPE_INT64, FDP.TYPE_UINT32, FDP.TYPE_UINT64, FDP.TYPE_SINT32, FDP.TYPE_SINT64}
CPP_TYPES = {FDP.TYPE_DOUBLE: "double", FDP.TYPE_FLOAT: "double", FDP.TYPE_INT32: "int", FDP.TYPE_INT64: "long",
             FDP.TYPE_UINT32: "unsigned", FDP.TYPE_UINT64: "unsigned long", FDP.TYPE_SINT32: "int",
             FDP.TYPE_SINT64: "long", FDP.TYPE_STRING: "const char*"}
RULE_FIELD_NUMBER = 50100  # sph.v1.rule on google.protobuf.FieldOptions (field_rule.proto)


def read_varint(data, i):
    shift = value = 0
    while True:
        b = data[i]
        i += 1
        value |= (b & 0x7F) << shift
        shift += 7
        if not b & 0x80:
            return value, i


def rule_bytes(options):
    """The serialized FieldRule in a field's options (an extension this pool's FieldOptions does
    not know, so kept as an unknown field), or None."""
    data, i = options.SerializeToString(), 0
    while i < len(data):
        key, i = read_varint(data, i)
        number, wire = key >> 3, key & 7
        if wire == 0:
            _, i = read_varint(data, i)
        elif wire == 1:
            i += 8
        elif wire == 5:
            i += 4
        elif wire == 2:
            n, i = read_varint(data, i)
            if number == RULE_FIELD_NUMBER:
                return data[i:i + n]
            i += n
        else:
            raise ValueError(f"unexpected wire type {wire} in field options")
    return None


def short_enum(e, name):
    """The name a case file writes for an enum value: without the enum's prefix, in lower case
    (KERNEL_WENDLAND_C2 → wendland_c2), as caselib/src/yaml_check.cpp reads it."""
    prefix = re.sub(r"(?<!^)([A-Z])", r"_\1", e.name).upper() + "_"
    return (name[len(prefix):] if name.startswith(prefix) else name).lower()


def unspecified(v):
    return v.number == 0 and "UNSPECIFIED" in v.name


def number_text(v):
    return f"{v:g}" if v != int(v) or abs(v) >= 1e6 else str(int(v))


def range_text(rule, integer):
    """As caselib/src/field_rules.cpp's range_text: the error message and this page say it alike."""
    lo, hi = rule.HasField("min"), rule.HasField("max")
    if lo and hi:
        if integer and not rule.min_exclusive and not rule.max_exclusive and rule.max - rule.min == 1:
            return f"{number_text(rule.min)} or {number_text(rule.max)}"
        return (f"in {'(' if rule.min_exclusive else '['}{number_text(rule.min)}, {number_text(rule.max)}"
                f"{')' if rule.max_exclusive else ']'}")
    if lo:
        return f"{'>' if rule.min_exclusive else '≥'} {number_text(rule.min)}"
    if hi:
        return f"{'<' if rule.max_exclusive else '≤'} {number_text(rule.max)}"
    return ""


def snake(name):
    return re.sub(r"(?<!^)(?=[A-Z])", "_", name).lower()


class Declarations:
    """The messages and enums of the descriptor set, with each field's comment and rule."""

    def __init__(self, descriptor_set):
        fds = descriptor_pb2.FileDescriptorSet()
        with open(descriptor_set, "rb") as f:
            fds.ParseFromString(f.read())
        pool = descriptor_pool.DescriptorPool()
        for file in fds.file:
            pool.Add(file)
        self.FieldRule = message_factory.MessageFactory(pool).GetPrototype(pool.FindMessageTypeByName("sph.v1.FieldRule"))
        self.enums, self.messages = {}, {}
        for file in fds.file:
            prefix = "." + file.package
            for i, e in enumerate(file.enum_type):
                self.enums[f"{prefix}.{e.name}"] = (file, [5, i], e)
            stack = [(f"{prefix}.{m.name}", [4, i], m) for i, m in enumerate(file.message_type)]
            while stack:
                name, path, m = stack.pop()
                self.messages[name] = (file, path, m)
                stack += [(f"{name}.{n.name}", path + [3, j], n) for j, n in enumerate(m.nested_type)]
                for j, e in enumerate(m.enum_type):
                    self.enums[f"{name}.{e.name}"] = (file, path + [4, j], e)

    @staticmethod
    def comment(file, path):
        """The leading and trailing comments of the element at `path` (SourceCodeInfo), as one line."""
        for loc in file.source_code_info.location:
            if list(loc.path) == path:
                text = " ".join(part.strip() for part in (loc.leading_comments, loc.trailing_comments) if part.strip())
                return " ".join(text.split())
        return ""

    def rule(self, field):
        raw = rule_bytes(field.options)
        return self.FieldRule.FromString(raw) if raw is not None else self.FieldRule()

    def fields(self, name):
        """(field, comment, rule) of each field of message `name`."""
        file, path, m = self.messages[name]
        return [(f, self.comment(file, path + [2, k]), self.rule(f)) for k, f in enumerate(m.field)]

    def case_messages(self):
        """The messages a case file can hold, in the order a reader meets them from CaseSpec, each
        with the paths it is found at."""
        order, places = [], {}

        def visit(name, place):  # every path a message is found at (case.proto has no recursive message)
            places.setdefault(name, []).append(place)
            if name not in order:
                order.append(name)
            for f, _, _ in self.fields(name):
                if f.type == FDP.TYPE_MESSAGE:
                    item = "[]" if f.label == FDP.LABEL_REPEATED else ""
                    visit(f.type_name, f"{place}.{f.name}{item}".lstrip("."))

        visit(".sph.v1.CaseSpec", "")
        return order, places

    def case_enums(self, messages):
        seen = []
        for name in messages:
            for f, _, _ in self.fields(name):
                if f.type == FDP.TYPE_ENUM and f.type_name not in seen:
                    seen.append(f.type_name)
        return seen


def write_schema(d, out):
    def enum_schema(type_name):
        file, path, e = d.enums[type_name]
        # Case files write a value's short name (KERNEL_WENDLAND_C2 → wendland_c2); the wire
        # names are accepted too (with a warning from sphctl). *_UNSPECIFIED is never offered.
        named = [v for v in e.value if not unspecified(v)]
        values = [short_enum(e, v.name) for v in named] + [v.name for v in named]
        notes = [f"{short_enum(e, v.name)}: {c}" for k, v in enumerate(e.value)
                 if (c := d.comment(file, path + [2, k])) and not unspecified(v)]
        text = d.comment(file, path)
        return {"enum": values, "description": " ".join(x for x in [text, "; ".join(notes)] if x)}

    # A number may be written as an expression of the case's parameters (text; sphctl validate
    # works it out and checks the result).
    EXPRESSION = {"type": "string", "description": "an expression of the case's parameters, e.g. U_oil / 4"}

    def field_schema(f, rule):
        if f.type == FDP.TYPE_MESSAGE:
            entry = d.messages[f.type_name][2]
            if entry.options.map_entry:
                value = next(x for x in entry.field if x.name == "value")
                item = field_schema(value, d.rule(value))
                if value.type_name == ".sph.v1.Parameter":  # `U_oil: 0.085`, its value alone
                    item = {"anyOf": [item, {"type": "number"}, EXPRESSION]}
                return {"type": "object", "additionalProperties": item}
            s = {"$ref": "#/definitions/" + f.type_name.lstrip(".")}
        elif f.type == FDP.TYPE_ENUM:
            s = enum_schema(f.type_name)
        else:
            s = dict(SCALARS[f.type])  # numbers finite: NaN and infinities are errors of a case
            if rule.HasField("min"):  # a field with a default is optional: written, it is judged
                s["exclusiveMinimum" if rule.min_exclusive else "minimum"] = rule.min
            if rule.HasField("max"):
                s["exclusiveMaximum" if rule.max_exclusive else "maximum"] = rule.max
            if s["type"] in ("number", "integer"):
                s = {"anyOf": [s, EXPRESSION]}
        if f.label == FDP.LABEL_REPEATED:
            s = {"type": "array", "items": s}
        return s

    definitions = {}
    for name in sorted(d.case_messages()[0]):
        file, path, m = d.messages[name]
        if m.options.map_entry:
            continue
        props = {}
        for f, text, rule in d.fields(name):
            s = field_schema(f, rule)
            notes = [text.rstrip(".") + "."] if text else []
            if rule.unit:
                notes.append(f"Unit: {rule.unit}.")
            if rule.default_value:
                notes.append(f"Default: {rule.default_value}.")
                lit = numeric_default(f, rule)
                if lit is not None and "$ref" not in s:
                    s["default"] = json.loads(lit) if f.type == FDP.TYPE_STRING else float(lit)
            if rule.required:
                notes.append("Required.")
            if notes:
                text = " ".join(notes)
                s = {**s, "description": text} if "$ref" not in s else {"allOf": [s], "description": text}
            props[f.name] = s
        schema = {"type": "object", "additionalProperties": False, "properties": props}
        text = d.comment(file, path)
        if text:
            schema["description"] = text
        # A oneof (not proto3's `optional`): at most one of its fields.
        groups = {}
        for f in m.field:
            if f.HasField("oneof_index") and not f.proto3_optional:
                groups.setdefault(f.oneof_index, []).append(f.name)
        exclusions = [{"not": {"required": [a, b]}} for g in groups.values() for i, a in enumerate(g) for b in g[i + 1:]]
        if exclusions:
            schema["allOf"] = exclusions
        definitions[name.lstrip(".")] = schema
    root = dict(definitions["sph.v1.CaseSpec"])
    root.update({
        "$schema": "http://json-schema.org/draft-07/schema#",
        "$id": "https://sph.invalid/schema/case.schema.json",
        "title": "sph case file (sph.v1.CaseSpec)",
        "definitions": definitions,
    })
    with open(out, "w", encoding="utf-8") as f:
        json.dump(root, f, indent=1, ensure_ascii=False, sort_keys=True)
        f.write("\n")


def numeric_default(f, rule):
    """The default as a C++ literal, or None when the rule states it in words (the engine derives it)."""
    if not rule.default_value or f.label == FDP.LABEL_REPEATED:
        return None
    if f.type == FDP.TYPE_STRING:
        return json.dumps(rule.default_value)
    try:
        v = float(rule.default_value)
    except ValueError:
        return None
    if f.type in INTEGERS:
        if v != int(v):
            raise SystemExit(f"{f.name}: an integer field's default must be whole, not {rule.default_value}")
        return str(int(v))
    return repr(v)


def check_default(name, f, rule):
    """A numeric default must itself lie in the field's range: a case that leaves the field out
    must pass the checks it would fail if the default were written."""
    lit = numeric_default(f, rule)
    if lit is None or f.type == FDP.TYPE_STRING:
        return
    v = float(lit)
    lo_ok = not rule.HasField("min") or (v > rule.min if rule.min_exclusive else v >= rule.min)
    hi_ok = not rule.HasField("max") or (v < rule.max if rule.max_exclusive else v <= rule.max)
    if not (lo_ok and hi_ok):
        raise SystemExit(f"{name}.{f.name}: default {rule.default_value} is outside its range {range_text(rule, f.type in INTEGERS)}")


def write_cpp(d, out):
    messages, _ = d.case_messages()
    lines = []
    for name in messages:
        short = name.rsplit(".", 1)[1]
        for f, text, rule in d.fields(name):
            check_default(short, f, rule)
            lit = numeric_default(f, rule)
            if lit is None:
                continue
            unit = f", {rule.unit}" if rule.unit else ""
            lines.append(f"inline constexpr {CPP_TYPES[f.type]} {snake(short)}_{f.name} = {lit};  // {short}.{f.name}{unit}")
    with open(out, "w", encoding="utf-8") as o:
        o.write("// The defaults case.proto declares on its fields ((sph.v1.rule) default_value), as the engine's\n"
                "// configuration and the case's translation to it take them. Generated by\n"
                "// caselib/schema/generate.py from proto/sph/v1/case.proto: edit the proto, not this file (the\n"
                "// test generated.up_to_date fails when this copy differs from what the proto gives).\n"
                "#pragma once\n\nnamespace sph::case_defaults {\n\n")
        o.write("\n".join(lines) + "\n\n}  // namespace sph::case_defaults\n")


def write_docs(d, out):
    messages, places = d.case_messages()
    enums = d.case_enums(messages)

    def type_text(f):
        if f.type == FDP.TYPE_MESSAGE or f.type == FDP.TYPE_ENUM:
            n = f.type_name.rsplit(".", 1)[1]
            t = f"[{n}](#{n.lower()})"
        else:
            t = {FDP.TYPE_BOOL: "bool", FDP.TYPE_STRING: "string"}.get(f.type, "integer" if f.type in INTEGERS else "number")
        return f"list of {t}" if f.label == FDP.LABEL_REPEATED else t

    def default_text(f, rule):
        if rule.default_value:
            return f"`{rule.default_value}`" if numeric_default(f, rule) else rule.default_value
        if rule.required:
            return "required"
        if f.label == FDP.LABEL_REPEATED or f.type == FDP.TYPE_MESSAGE:
            return "—"
        if f.type == FDP.TYPE_ENUM:
            file, path, e = d.enums[f.type_name]
            zero = next(v for v in e.value if v.number == 0)
            meaning = d.comment(file, path + [2, list(e.value).index(zero)])
            if unspecified(zero):
                return meaning or "—"
            return f"`{short_enum(e, zero.name)}`" + (f" ({meaning})" if meaning else "")
        return {FDP.TYPE_BOOL: "`false`", FDP.TYPE_STRING: "—"}.get(f.type, "`0`")

    def cell(text):
        return text.replace("|", "\\|")

    w = ["# Case fields", "",
         "Every field of a case file, as proto/sph/v1/case.proto declares it: its type, unit, default and",
         "the values accepted, with its description. This page is generated from the proto",
         "(caselib/schema/generate.py; tests/run fails when it is stale), so it is always the case format",
         "the build accepts. [case-format.md](case-format.md) is the guide: how a case is written and",
         "checked, examples, and the rules that join fields. A field left out takes its default (a",
         "default in words is computed by the engine); a required field must be given; a number outside",
         "its accepted values is refused, naming the field, the value and the range.", ""]
    for name in messages:
        file, path, m = d.messages[name]
        short = name.rsplit(".", 1)[1]
        w.append(f"## {short}")
        where = [p for p in places[name] if p]
        if where:
            w.append("At " + ", ".join(f"`{p}`" for p in where[:6]) + (", …" if len(where) > 6 else "") + ".")
        else:
            w.append("The top level of a case file.")
        text = d.comment(file, path)
        if text:
            w += ["", text]
        w += ["", "| field | type | unit | default | accepted | description |", "|---|---|---|---|---|---|"]
        oneofs = {}
        for f in m.field:
            if f.HasField("oneof_index") and not f.proto3_optional:
                oneofs.setdefault(f.oneof_index, []).append(f.name)
        for f, text, rule in d.fields(name):
            accepted = range_text(rule, f.type in INTEGERS)
            if f.type == FDP.TYPE_ENUM:
                accepted = "a name of " + type_text(f)
            if f.HasField("oneof_index") and not f.proto3_optional:
                others = [o for o in oneofs[f.oneof_index] if o != f.name]
                text = (text + " " if text else "") + "Not with " + ", ".join(f"`{o}`" for o in others) + "."
            w.append(f"| `{f.name}` | {type_text(f)} | {rule.unit or '—'} | {cell(default_text(f, rule))} | "
                     f"{cell(accepted) or '—'} | {cell(text)} |")
        w.append("")
    w += ["## Enums", ""]
    for name in enums:
        file, path, e = d.enums[name]
        short = name.rsplit(".", 1)[1]
        w += [f"### {short}"]
        text = d.comment(file, path)
        if text:
            w += ["", text]
        w += ["", "| name | wire name (also read) | meaning |", "|---|---|---|"]
        for k, v in enumerate(e.value):
            if unspecified(v):
                continue
            w.append(f"| `{short_enum(e, v.name)}` | `{v.name}` | {cell(d.comment(file, path + [2, k]))} |")
        w.append("")
    with open(out, "w", encoding="utf-8") as o:
        o.write("\n".join(w))


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("descriptor_set")
    p.add_argument("--schema")
    p.add_argument("--cpp")
    p.add_argument("--docs")
    a = p.parse_args()
    d = Declarations(a.descriptor_set)
    if a.schema:
        write_schema(d, a.schema)
    if a.cpp:
        write_cpp(d, a.cpp)
    if a.docs:
        write_docs(d, a.docs)


if __name__ == "__main__":
    main()
