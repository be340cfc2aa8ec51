"""CTest farm.openjd: scripts/dogwalk.openjd.yaml, without an OpenJD runtime.

The OpenJD CLI cannot be installed here (it comes from PyPI), so this test
does what a runtime would, by the 2023-09 specification:
  1. checks the template's structure: the required fields and their types,
     identifiers, known keys, the TASK_CHUNKING extension for CHUNK[INT],
     step dependencies, and that every {{...}} reference names a parameter,
     task parameter or embedded file in scope (and a checker self-test: it
     rejects templates broken in each of those ways);
  2. expands the Render step for a 30-frame script in contiguous chunks of 7
     ("0-6" ... "28-29", as the specification's CHUNK[INT] gives them), runs
     each command with its arguments (no shell, as OpenJD does), and checks
     the frames equal a local `dogwalk render` byte for byte, that stdout
     holds only openjd_ lines reaching 100, and that a one-frame chunk
     ("29-29") and a retried chunk work;
  3. materializes the Video step's embedded file, runs it, and checks the
     video has 30 frames.
What this cannot show: that a real scheduler (Deadline Cloud, the openjd CLI)
accepts the template; docs/scale-out.md says so.

    /usr/bin/python3 tests/farm/openjd_test.py DOGWALK SOURCE_DIR
Python: Debian's python3 with python3-yaml (scripts/setup.sh installs it).
"""
import copy
import os
import re
import shutil
import subprocess
import sys
import tempfile

try:
    import yaml
except ImportError:
    sys.exit("farm.openjd: FAIL: no yaml module in %s; scripts/setup.sh installs python3-yaml "
             "for Debian's /usr/bin/python3" % sys.executable)

IDENTIFIER = re.compile(r"^[A-Za-z_][A-Za-z0-9_]{0,63}$")
EXTENSION = re.compile(r"^[A-Z_0-9]{3,128}$")
KNOWN_EXTENSIONS = {"TASK_CHUNKING", "REDACTED_ENV_VARS", "FEATURE_BUNDLE_1", "EXPR"}
REFERENCE = re.compile(r"\{\{\s*([A-Za-z_][A-Za-z0-9_.]*)\s*\}\}")
CC = re.compile(r"[\x00-\x1f\x7f-\x9f]")

ROOT_KEYS = {"specificationVersion", "$schema", "extensions", "name", "description",
             "parameterDefinitions", "jobEnvironments", "steps"}
PARAM_KEYS = {
    "STRING": {"name", "type", "description", "default", "allowedValues", "minLength",
               "maxLength", "userInterface"},
    "PATH": {"name", "type", "description", "default", "allowedValues", "minLength",
             "maxLength", "objectType", "dataFlow", "userInterface"},
    "INT": {"name", "type", "description", "default", "allowedValues", "minValue", "maxValue",
            "userInterface"},
    "FLOAT": {"name", "type", "description", "default", "allowedValues", "minValue",
              "maxValue", "userInterface"},
}
STEP_KEYS = {"name", "description", "dependencies", "stepEnvironments", "hostRequirements",
             "parameterSpace", "script"}
ACTION_KEYS = {"command", "args", "timeout", "cancelation"}


def check_template(t):
    """Every problem found, as strings; empty when the template is well formed."""
    errors = []
    err = errors.append
    if not isinstance(t, dict):
        return ["the template is not a mapping"]
    if t.get("specificationVersion") != "jobtemplate-2023-09":
        err("specificationVersion must be 'jobtemplate-2023-09', got %r" % t.get("specificationVersion"))
    for key in set(t) - ROOT_KEYS:
        err("unknown top-level key %r" % key)
    extensions = t.get("extensions", [])
    if "extensions" in t and (not isinstance(extensions, list) or not extensions):
        err("extensions must be a non-empty list")
        extensions = []
    for e in extensions:
        if not isinstance(e, str) or not EXTENSION.match(e) or e not in KNOWN_EXTENSIONS:
            err("unknown extension %r" % (e,))
    name = t.get("name")
    if not isinstance(name, str) or not 1 <= len(name) <= 128 or CC.search(name):
        err("name must be 1-128 characters without control characters, got %r" % (name,))
    params = t.get("parameterDefinitions", [])
    if "parameterDefinitions" in t and (not isinstance(params, list) or not 1 <= len(params) <= 50):
        err("parameterDefinitions must hold 1-50 definitions")
        params = []
    types = {}
    for p in params:
        pname, ptype = p.get("name"), p.get("type")
        if not isinstance(pname, str) or not IDENTIFIER.match(pname):
            err("parameter name %r is not an identifier" % (pname,))
            continue
        if pname in types:
            err("parameter %s is defined twice" % pname)
        if ptype not in PARAM_KEYS:
            err("parameter %s: type %r is not STRING, PATH, INT or FLOAT" % (pname, ptype))
            continue
        types[pname] = ptype
        for key in set(p) - PARAM_KEYS[ptype]:
            err("parameter %s: unknown key %r for type %s" % (pname, key, ptype))
        if ptype == "PATH":
            if p.get("objectType", "DIRECTORY") not in ("FILE", "DIRECTORY"):
                err("parameter %s: objectType must be FILE or DIRECTORY" % pname)
            if p.get("dataFlow", "NONE") not in ("NONE", "IN", "OUT", "INOUT"):
                err("parameter %s: dataFlow must be NONE, IN, OUT or INOUT" % pname)
        if "default" in p:
            d = p["default"]
            if ptype == "INT" and (isinstance(d, bool) or not isinstance(d, int)):
                err("parameter %s: default %r is not an integer" % (pname, d))
            elif ptype == "INT":
                if "minValue" in p and d < p["minValue"]:
                    err("parameter %s: default %r is below minValue" % (pname, d))
                if "maxValue" in p and d > p["maxValue"]:
                    err("parameter %s: default %r is above maxValue" % (pname, d))
            if ptype in ("STRING", "PATH") and not isinstance(d, str):
                err("parameter %s: default %r is not a string (quote it)" % (pname, d))
            if "allowedValues" in p and d not in p["allowedValues"]:
                err("parameter %s: default %r is not among allowedValues" % (pname, d))
    for key in ("description",):
        check_refs(t.get(key, ""), types, set(), set(), "the job's " + key, errors, job_level=True)
    check_refs(name or "", types, set(), set(), "the job's name", errors, job_level=True)

    steps = t.get("steps")
    if not isinstance(steps, list) or not steps:
        err("steps must be a non-empty list")
        return errors
    names = [s.get("name") for s in steps]
    for s in steps:
        sname = s.get("name")
        where = "step %r" % (sname,)
        if not isinstance(sname, str) or not 1 <= len(sname) <= 64 or CC.search(sname):
            err("%s: name must be 1-64 characters" % where)
        if names.count(sname) > 1:
            err("%s: two steps have this name" % where)
        for key in set(s) - STEP_KEYS:
            err("%s: unknown key %r" % (where, key))
        deps = s.get("dependencies", [])
        if "dependencies" in s and (not isinstance(deps, list) or not deps):
            err("%s: dependencies must be a non-empty list" % where)
            deps = []
        for d in deps:
            target = d.get("dependsOn") if isinstance(d, dict) else None
            if target not in names or target == sname:
                err("%s: dependsOn %r is not another step" % (where, target))
        task_params = set()
        space = s.get("parameterSpace")
        if space is not None:
            defs = space.get("taskParameterDefinitions")
            if not isinstance(defs, list) or not 1 <= len(defs) <= 16:
                err("%s: taskParameterDefinitions must hold 1-16 definitions" % where)
                defs = []
            chunked = [d for d in defs if d.get("type") == "CHUNK[INT]"]
            if len(chunked) > 1:
                err("%s: at most one CHUNK[INT] task parameter" % where)
            for d in defs:
                dname, dtype = d.get("name"), d.get("type")
                if not isinstance(dname, str) or not IDENTIFIER.match(dname):
                    err("%s: task parameter name %r is not an identifier" % (where, dname))
                    continue
                task_params.add(dname)
                if dtype not in ("INT", "FLOAT", "STRING", "PATH", "CHUNK[INT]"):
                    err("%s: task parameter %s has unknown type %r" % (where, dname, dtype))
                if "range" not in d:
                    err("%s: task parameter %s has no range" % (where, dname))
                check_refs(d.get("range", ""), types, set(), set(), where + " range", errors)
                if dtype == "CHUNK[INT]":
                    if "TASK_CHUNKING" not in extensions:
                        err("%s: CHUNK[INT] needs the TASK_CHUNKING extension" % where)
                    chunks = d.get("chunks")
                    if not isinstance(chunks, dict) or "defaultTaskCount" not in chunks:
                        err("%s: CHUNK[INT] %s needs chunks.defaultTaskCount" % (where, dname))
                        chunks = {}
                    if chunks.get("rangeConstraint") not in ("CONTIGUOUS", "NONCONTIGUOUS"):
                        err("%s: chunks.rangeConstraint must be CONTIGUOUS or NONCONTIGUOUS" % where)
                    for key in set(chunks) - {"defaultTaskCount", "targetRuntimeSeconds", "rangeConstraint"}:
                        err("%s: unknown chunks key %r" % (where, key))
                    check_refs(str(chunks.get("defaultTaskCount", "")), types, set(), set(),
                               where + " defaultTaskCount", errors)
        script = s.get("script")
        if not isinstance(script, dict) or not isinstance(script.get("actions"), dict):
            err("%s: script.actions is required" % where)
            continue
        files = set()
        for f in script.get("embeddedFiles", []) or []:
            if not IDENTIFIER.match(str(f.get("name", ""))):
                err("%s: embedded file name %r is not an identifier" % (where, f.get("name")))
            if f.get("type") != "TEXT" or not f.get("data"):
                err("%s: embedded file %r must be type TEXT with data" % (where, f.get("name")))
            if "/" in str(f.get("filename", "")):
                err("%s: embedded file name %r must not hold a folder" % (where, f.get("filename")))
            files.add(f.get("name"))
        for f in script.get("embeddedFiles", []) or []:
            check_refs(f.get("data", ""), types, task_params, files, where + " embedded file", errors)
        actions = script["actions"]
        for key in set(actions) - {"onRun"}:
            err("%s: unknown action %r" % (where, key))
        action = actions.get("onRun")
        if not isinstance(action, dict) or not isinstance(action.get("command"), str) or not action["command"]:
            err("%s: onRun.command is required" % where)
            continue
        for key in set(action) - ACTION_KEYS:
            err("%s: unknown onRun key %r" % (where, key))
        args = action.get("args", [])
        if not isinstance(args, list) or not all(isinstance(a, str) for a in args):
            err("%s: onRun.args must be a list of strings (quote numbers)" % where)
            args = []
        for text in [action["command"]] + args:
            check_refs(text, types, task_params, files, where + " onRun", errors)
        cancel = action.get("cancelation")
        if cancel is not None:
            if cancel.get("mode") not in ("TERMINATE", "NOTIFY_THEN_TERMINATE"):
                err("%s: cancelation.mode must be TERMINATE or NOTIFY_THEN_TERMINATE" % where)
            period = cancel.get("notifyPeriodInSeconds", 120)
            if cancel.get("mode") == "TERMINATE" and "notifyPeriodInSeconds" in cancel:
                err("%s: TERMINATE takes no notifyPeriodInSeconds" % where)
            if not isinstance(period, int) or not 1 <= period <= 600:
                err("%s: notifyPeriodInSeconds must be 1-600" % where)
    # No cycles among the steps.
    deps = {s.get("name"): [d.get("dependsOn") for d in s.get("dependencies", []) or []] for s in steps}
    seen, visiting = set(), set()

    def visit(n):
        if n in visiting:
            err("the steps' dependencies form a cycle through %r" % n)
            return
        if n in seen or n not in deps:
            return
        visiting.add(n)
        for m in deps[n]:
            visit(m)
        visiting.discard(n)
        seen.add(n)
    for n in deps:
        visit(n)
    return errors


def check_refs(text, types, task_params, files, where, errors, job_level=False):
    for ref in REFERENCE.findall(str(text)):
        parts = ref.split(".")
        ok = False
        if len(parts) == 2 and parts[0] in ("Param", "RawParam") and parts[1] in types:
            # A PATH parameter's mapped value exists only on the worker.
            ok = not (job_level and parts[0] == "Param" and types[parts[1]] == "PATH")
        elif len(parts) == 3 and parts[:2] in (["Task", "Param"], ["Task", "RawParam"]):
            ok = parts[2] in task_params
        elif len(parts) == 3 and parts[:2] == ["Task", "File"]:
            ok = parts[2] in files
        elif ref in ("Session.WorkingDirectory", "Session.HasPathMappingRules", "Session.PathMappingRulesFile"):
            ok = not job_level
        if not ok:
            errors.append("%s: {{%s}} names nothing in scope" % (where, ref))


def int_range(expr):
    """The values of an <IntRangeExpr> (specification 3.4.1.1.1), in increasing order."""
    values = []
    for element in expr.split(","):
        m = re.fullmatch(r"\s*(-?\d+)\s*(?:-\s*(-?\d+)\s*(?::\s*(-?\d+)\s*)?)?", element)
        if not m:
            raise ValueError("not a range expression: %r" % expr)
        a = int(m.group(1))
        b = int(m.group(2)) if m.group(2) is not None else a
        step = int(m.group(3)) if m.group(3) is not None else 1
        if step == 0:
            raise ValueError("a step of 0 in %r" % expr)
        part = list(range(a, b + 1, step)) if step > 0 else list(range(a, b - 1, step))
        if set(part) & set(values):
            raise ValueError("ranges overlap in %r" % expr)
        values += part or [a]
    return sorted(values)


def contiguous_chunks(values, count):
    """Chunks of at most `count` consecutive values, as "A-B" (CHUNK[INT], CONTIGUOUS)."""
    chunks, run = [], []
    for v in values:
        if run and (v != run[-1] + 1 or len(run) == count):
            chunks.append(run)
            run = []
        run.append(v)
    if run:
        chunks.append(run)
    return ["%d-%d" % (c[0], c[-1]) for c in chunks]


def resolve(text, values):
    def one(m):
        if m.group(1) not in values:
            raise KeyError("{{%s}} has no value" % m.group(1))
        return str(values[m.group(1)])
    return REFERENCE.sub(one, str(text))


def fail(message):
    sys.exit("farm.openjd: FAIL: " + message)


def main():
    dogwalk, src = os.path.realpath(sys.argv[1]), os.path.realpath(sys.argv[2])
    template_path = os.path.join(src, "scripts", "dogwalk.openjd.yaml")
    with open(template_path) as f:
        template = yaml.safe_load(f)

    # --- 1. structure, and the checker's own self-test
    problems = check_template(template)
    if problems:
        fail("%s:\n  " % template_path + "\n  ".join(problems))
    def broken(change, expect):
        t = copy.deepcopy(template)
        change(t)
        found = check_template(t)
        if not any(expect in p for p in found):
            fail("the checker missed a template with %s: it found %r" % (expect, found))
    broken(lambda t: t.pop("extensions"), "needs the TASK_CHUNKING extension")
    broken(lambda t: t.update(specificationVersion="jobtemplate-2024-01"), "specificationVersion")
    broken(lambda t: t["steps"][0]["script"]["actions"]["onRun"]["args"].append("{{Param.Nope}}"),
           "{{Param.Nope}} names nothing")
    broken(lambda t: t["steps"][1]["dependencies"][0].update(dependsOn="Rendr"), "dependsOn 'Rendr'")
    broken(lambda t: t["steps"][0]["script"]["actions"]["onRun"]["args"].append(5), "list of strings")
    broken(lambda t: t["parameterDefinitions"][0].update(name="9lives"), "not an identifier")
    broken(lambda t: t["steps"][0]["parameterSpace"]["taskParameterDefinitions"][0]["chunks"].pop(
        "rangeConstraint"), "rangeConstraint")
    broken(lambda t: t.update(name="dogwalk {{Param.Script}}"), "{{Param.Script}} names nothing")
    steps = {s["name"]: s for s in template["steps"]}
    if set(steps) != {"Render", "Video"} or steps["Video"]["dependencies"] != [{"dependsOn": "Render"}]:
        fail("expected a Render step and a Video step that depends on it")
    frame_param = steps["Render"]["parameterSpace"]["taskParameterDefinitions"][0]
    if frame_param["type"] != "CHUNK[INT]" or frame_param["chunks"]["rangeConstraint"] != "CONTIGUOUS":
        fail("the Render step's task parameter must be a contiguous CHUNK[INT]")
    print("farm.openjd: case 1 ok: the template is well formed; the checker rejects 8 broken ones")

    # --- 2. the Render step, chunk by chunk, as a runtime would run it
    tmp = tempfile.mkdtemp(prefix="dogwalk-openjd-test.")
    try:
        script = os.path.join(tmp, "walk.txt")
        with open(script, "w") as f:
            f.write("duration 1\nsize 160x90\n0 1.0\n1 2.4\n")
        subprocess.run([dogwalk, "render", script, "--quiet", "--output",
                        os.path.join(tmp, "local", "walk.%04d.png")], check=True)
        local = sorted(os.listdir(os.path.join(tmp, "local")))
        if len(local) != 30:
            fail("the local render wrote %d frames, expected 30" % len(local))
        submitted = {"Script": script, "OutputDir": os.path.join(tmp, "out"), "FramePrefix": "walk",
                     "Frames": "0-29", "ChunkSize": 7, "Size": "160x90", "Format": "png",
                     "Threads": 1, "Fps": "30", "Video": os.path.join(tmp, "out.mp4"),
                     "Dogwalk": dogwalk, "MakeVideo": os.path.join(src, "scripts", "make-video.sh")}
        job = {}
        for p in template["parameterDefinitions"]:
            value = submitted.get(p["name"], p.get("default"))
            if value is None:
                fail("parameter %s has no default and the test gives no value" % p["name"])
            if "allowedValues" in p and value not in p["allowedValues"]:
                fail("parameter %s: %r is not allowed" % (p["name"], value))
            job["Param." + p["name"]] = job["RawParam." + p["name"]] = value
        values = int_range(resolve(frame_param["range"], job))
        count = int(resolve(frame_param["chunks"]["defaultTaskCount"], job))
        chunks = contiguous_chunks(values, count)
        if chunks != ["0-6", "7-13", "14-20", "21-27", "28-29"]:
            fail("the chunks are %r" % chunks)
        action = steps["Render"]["script"]["actions"]["onRun"]

        def run_task(frame, values_=job):
            task = dict(values_, **{"Task.Param.Frame": frame, "Task.RawParam.Frame": frame})
            argv = [resolve(action["command"], task)] + [resolve(a, task) for a in action["args"]]
            r = subprocess.run(argv, capture_output=True, text=True)
            if r.returncode != 0:
                fail("task %s exited %d: %s" % (frame, r.returncode, r.stderr))
            lines = r.stdout.splitlines()
            if not lines or any(not re.fullmatch(r"openjd_(progress: \d+(\.\d+)?|status: .+)", l) for l in lines):
                fail("task %s printed other than openjd_ lines on stdout: %r" % (frame, r.stdout))
            if "openjd_progress: 100" not in lines or not lines[-1].startswith("openjd_status: wrote"):
                fail("task %s did not report 100 %% and a closing status: %r" % (frame, lines))
            return lines
        for chunk in chunks:
            run_task(chunk)
        out = sorted(os.listdir(submitted["OutputDir"]))
        if out != local:
            fail("the chunks wrote %r, the local render %r" % (out, local))
        for name in local:
            with open(os.path.join(tmp, "local", name), "rb") as a, open(os.path.join(submitted["OutputDir"], name), "rb") as b:
                if a.read() != b.read():
                    fail("%s differs from the local render's" % name)
        # A retried chunk keeps what is on disk; a one-frame chunk is "A-A".
        lines = run_task("14-20")
        if lines[0] != "openjd_status: rendering 0 frames (7 kept on disk)":
            fail("a retried chunk did not keep its frames: %r" % lines)
        single = dict(job, **{"Param.OutputDir": os.path.join(tmp, "single"),
                              "RawParam.OutputDir": os.path.join(tmp, "single")})
        if contiguous_chunks(int_range("29"), 1) != ["29-29"]:
            fail("a one-frame chunk is not '29-29'")
        run_task("29-29", single)
        with open(os.path.join(tmp, "single", "walk.0029.png"), "rb") as a, open(os.path.join(tmp, "local", "walk.0029.png"), "rb") as b:
            if a.read() != b.read():
                fail("the one-frame chunk 29-29 differs from the local render's frame 29")
        print("farm.openjd: case 2 ok: 5 chunks (0-6 ... 28-29) identical to the local render; retry and 29-29 ok")

        # --- 3. the Video step, with its embedded file written to a session folder
        video = steps["Video"]["script"]
        session = os.path.join(tmp, "session")
        os.mkdir(session)
        task = dict(job, **{"Session.WorkingDirectory": session})
        for f in video["embeddedFiles"]:
            path = os.path.join(session, f.get("filename", f["name"]))
            with open(path, "w") as out_file:
                out_file.write(resolve(f["data"], task))
            os.chmod(path, 0o500 if f.get("runnable") else 0o400)  # read-only, as the specification says
            task["Task.File." + f["name"]] = path
        argv = [resolve(video["actions"]["onRun"]["command"], task)] + [resolve(a, task) for a in video["actions"]["onRun"]["args"]]
        r = subprocess.run(argv, capture_output=True, text=True, cwd=session)
        if r.returncode != 0:
            fail("the Video step exited %d: %s%s" % (r.returncode, r.stdout, r.stderr))
        if "openjd_status: made %s" % submitted["Video"] not in r.stdout.splitlines():
            fail("the Video step did not report the video: %r" % r.stdout)
        probe = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                                "-show_entries", "stream=nb_read_frames", "-of", "csv=p=0", submitted["Video"]],
                               capture_output=True, text=True)
        if probe.stdout.strip() != "30":
            fail("the video has %r frames, expected 30: %s" % (probe.stdout.strip(), probe.stderr))
        print("farm.openjd: case 3 ok: the Video step made a 30-frame video")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
