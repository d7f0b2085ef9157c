#!/usr/bin/env python3
"""check_plugin_xml.py - the plugin's hand-written XML (Plugin/RuppertMesh.xml)
against the option table (ctest Contract.PluginXml, issue 20).

    python3 check_plugin_xml.py RUPPERT_MESH RuppertMesh.xml

The table is `RUPPERT_MESH --describe`'s (MeshOptionTable.h). For every
option with a vtk_property, the RuppertMesh proxy's property of that name:
  - exists, once, with command="Set<name>" and number_of_elements="1";
  - has default_values equal to the table's default (numbers as numbers; a
    Text option's is "");
  - Real and Integer: a DoubleRangeDomain or IntRangeDomain whose min is the
    table's minimum and whose max is the table's maximum, or absent when the
    table has none (null, or 2^53 for an integer). An IdTypeVectorProperty
    may go without a domain: ParaView 5.11 has no range domain for vtkIdType
    (vtkSMRangeDomainTemplate is instantiated for int and double only);
    if it has one, it must agree;
  - Choice: an EnumerationDomain whose (value, text) entries are exactly the
    choices' (value, label), in order;
  - Flag: a BooleanDomain, and a default of 0 or 1.
The other way: every property of the proxy that is not an InputProperty is
the vtk_property of a table option, so that the XML cannot grow a property
the table does not have.

Exit 0 when all agree, 1 otherwise (one FAIL line per disagreement).
"""

import os
import sys
import xml.etree.ElementTree as ElementTree

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import contract_table  # noqa: E402

PROXY = "RuppertMesh"
RANGE_DOMAINS = ("DoubleRangeDomain", "IntRangeDomain")


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def proxy_properties(xml_path):
    """{name: [element, ...]} of the RuppertMesh SourceProxy's properties."""
    root = ElementTree.parse(xml_path).getroot()
    proxies = [p for p in root.iter("SourceProxy") if p.get("name") == PROXY]
    if len(proxies) != 1:
        raise SystemExit("FAIL: %s has %d SourceProxy named %s" % (xml_path, len(proxies), PROXY))
    properties = {}
    for element in proxies[0]:
        if element.tag.endswith("Property"):
            properties.setdefault(element.get("name"), []).append(element)
    return properties


def check_range(checks, name, row, element):
    domains = [d for d in element if d.tag in RANGE_DOMAINS]
    if not domains:
        checks.check(element.tag == "IdTypeVectorProperty",
                     "%s: no DoubleRangeDomain or IntRangeDomain, the table's range is [%s, %s]"
                     % (name, row["minimum"], row["maximum"]))
        if element.tag == "IdTypeVectorProperty":
            print("NOTE: %s (IdTypeVectorProperty) has no range domain; the table's range is [%s, %s]"
                  % (name, row["minimum"], row["maximum"]))
        return
    if not checks.check(len(domains) == 1, "%s: %d range domains" % (name, len(domains))):
        return
    domain = domains[0]
    wanted = "DoubleRangeDomain" if element.tag == "DoubleVectorProperty" else "IntRangeDomain"
    checks.check(domain.tag == wanted, "%s: a %s on a %s (want %s)" % (name, domain.tag, element.tag, wanted))
    low = domain.get("min")
    checks.check(low is not None and number(low) == row["minimum"],
                 "%s: %s min=%r, the table's minimum is %r" % (name, domain.tag, low, row["minimum"]))
    high = domain.get("max")
    if contract_table.unbounded_maximum(row):
        checks.check(high is None, "%s: %s max=%r, the table has no maximum (%r)"
                     % (name, domain.tag, high, row["maximum"]))
    else:
        checks.check(high is not None and number(high) == row["maximum"],
                     "%s: %s max=%r, the table's maximum is %r" % (name, domain.tag, high, row["maximum"]))


def check_option(checks, row, element):
    name = row["vtk_property"]
    kind = row["kind"]
    checks.check(element.get("command") == "Set" + name,
                 "%s: command=%r, want 'Set%s'" % (name, element.get("command"), name))
    checks.check(element.get("number_of_elements") == "1",
                 "%s: number_of_elements=%r, want '1'" % (name, element.get("number_of_elements")))
    wanted_tag = {"text": ("StringVectorProperty",), "choice": ("IntVectorProperty",),
                  "flag": ("IntVectorProperty",),
                  "integer": ("IntVectorProperty", "IdTypeVectorProperty", "DoubleVectorProperty"),
                  "real": ("DoubleVectorProperty",)}[kind]
    checks.check(element.tag in wanted_tag, "%s: a %s for a %s option (want %s)"
                 % (name, element.tag, kind, " or ".join(wanted_tag)))

    default = element.get("default_values")
    if kind == "text":
        checks.check(default == "", "%s: default_values=%r, the table's default is '' (none)" % (name, default))
    else:
        checks.check(default is not None and number(default) == row["default"],
                     "%s: default_values=%r, the table's default is %r" % (name, default, row["default"]))

    domains = [d.tag for d in element if d.tag.endswith("Domain")]
    if kind in ("real", "integer"):
        check_range(checks, name, row, element)
    elif kind == "choice":
        enums = [d for d in element if d.tag == "EnumerationDomain"]
        if checks.check(len(enums) == 1, "%s: %d EnumerationDomain, want 1 (choices %s)"
                        % (name, len(enums), [c["name"] for c in row["choices"]])):
            entries = [(number(e.get("value")), e.get("text")) for e in enums[0] if e.tag == "Entry"]
            wanted = [(float(c["value"]), c["label"]) for c in row["choices"]]
            checks.check(entries == wanted, "%s: EnumerationDomain entries %s, the table's choices %s"
                         % (name, entries, wanted))
    elif kind == "flag":
        checks.check("BooleanDomain" in domains, "%s: no BooleanDomain for a flag (domains: %s)" % (name, domains))
        checks.check(default in ("0", "1"), "%s: a flag's default_values=%r, want '0' or '1'" % (name, default))
    if kind != "flag":
        checks.check("BooleanDomain" not in domains, "%s: a BooleanDomain on a %s option" % (name, kind))
    if kind != "choice":
        checks.check("EnumerationDomain" not in domains, "%s: an EnumerationDomain on a %s option" % (name, kind))


def main():
    if len(sys.argv) != 3:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    tool, xml_path = sys.argv[1:3]
    table = contract_table.describe(tool)
    properties = proxy_properties(xml_path)
    checks = contract_table.Checks("Contract.PluginXml")

    rows = [row for row in table["options"] if row["vtk_property"]]
    checks.check(len(rows) > 10, "the table has only %d options with a vtk_property" % len(rows))
    names = [row["vtk_property"] for row in rows]
    checks.check(len(set(names)) == len(names), "vtk_property names repeat in the table: %s" % names)
    for row in rows:
        name = row["vtk_property"]
        elements = properties.get(name, [])
        if not checks.check(len(elements) == 1, "option %s: the XML has %d properties named %s, want 1"
                            % (row["key"], len(elements), name)):
            continue
        check_option(checks, row, elements[0])

    # The other way: no property of the XML's own.
    for name, elements in sorted(properties.items()):
        for element in elements:
            if element.tag == "InputProperty":
                continue
            checks.check(name in names, "XML property %s (%s) is not the vtk_property of any option of the table"
                         % (name, element.tag))
    print("%d options with a vtk_property, %d XML properties (%d inputs)"
          % (len(rows), sum(len(e) for e in properties.values()),
             sum(1 for e in properties.values() for x in e if x.tag == "InputProperty")))
    return checks.finish()


if __name__ == "__main__":
    contract_table.main_guard(main)
