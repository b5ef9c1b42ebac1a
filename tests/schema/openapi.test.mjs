// Real answers of every endpoint, from the real server, validated against server/openapi.json with
// Ajv (pinned in package.json): each status must be documented for its operation and each body
// must match that response's schema. Deliberately wrong bodies must fail the same check.
// ORTHOGAIT_BIN names the binary (ctest sets it).
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { spawn } from "node:child_process";
import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import Ajv from "ajv";
import addFormats from "ajv-formats";

const root = fileURLToPath(new URL("../../", import.meta.url));
const bin = process.env.ORTHOGAIT_BIN ?? root + "build/bin/orthogait";
const doc = JSON.parse(readFileSync(root + "server/openapi.json", "utf8"));
// strict: false lets OpenAPI's own keywords (example, deprecated, ...) pass; nullable is Ajv's.
const ajv = new Ajv({ strict: false, allErrors: true });
addFormats(ajv);
ajv.addSchema(doc, "openapi.json");

const pointer = (...parts) => "/" + parts.map((p) => String(p).replace(/~/g, "~0").replace(/\//g, "~1")).join("/");
const deref = (ref) => ref.slice(2).split("/").map((p) => p.replace(/~1/g, "/").replace(/~0/g, "~"))
  .reduce((node, key) => node[key], doc);

// The validator of path/method/status's body, or an error string when the doc does not say.
function responseValidator(path, method, status, type = "application/json") {
  const op = doc.paths[path]?.[method];
  if (!op) return `no operation ${method} ${path}`;
  let resp = op.responses[String(status)];
  let at = pointer("paths", path, method, "responses", String(status));
  if (!resp) return `status ${status} is not documented for ${method} ${path}`;
  if (resp.$ref) {
    at = resp.$ref.slice(1);
    resp = deref(resp.$ref);
  }
  if (!resp.content) return null;  // documented without a body
  if (!resp.content[type]?.schema) return `no ${type} schema for ${method} ${path} ${status}`;
  return ajv.compile({ $ref: "openapi.json#" + at + pointer("content", type, "schema") });
}

function errorsOf(path, method, status, body, type) {
  const v = responseValidator(path, method, status, type);
  if (typeof v === "string") return [v];
  if (v === null) return [];
  return v(body) ? [] : v.errors.map((e) => `${e.instancePath} ${e.message}`);
}

let server, base;
const seen = [];  // [template, method, status, content type, body]
async function call(method, url, template, body, headers = {}) {
  const init = { method, headers: { ...headers } };
  if (body !== undefined) {
    init.body = typeof body === "string" ? body : JSON.stringify(body);
    init.headers["Content-Type"] ??= "application/json";
  }
  const res = await fetch(base + url, init);
  const type = (res.headers.get("content-type") ?? "").split(";")[0];
  const text = await res.text();
  const parsed = type === "application/json" ? JSON.parse(text) : text;
  seen.push([template, method.toLowerCase(), res.status, type, parsed]);
  return { status: res.status, body: parsed };
}

before(async () => {
  server = spawn(bin, ["serve", "--port", "0", "--threads", "2", "--max-evaluations", "5000000"], { stdio: ["ignore", "pipe", "ignore"] });
  base = await new Promise((resolve, reject) => {
    let out = "";
    server.stdout.on("data", (d) => {
      out += d;
      const m = out.match(/listening on (http:\/\/[0-9.]+:\d+)\//);
      if (m) resolve(m[1]);
    });
    server.on("exit", () => reject(new Error("the server did not start")));
  });
  const subject = { height_m: 1.65, mass_kg: 65 };
  await call("POST", "/api/v1/analyses", "/api/v1/analyses", { subject });
  await call("POST", "/api/v1/analyses", "/api/v1/analyses", { subject: { height_m: 1.65, mass_kg: -3 } });
  await call("POST", "/api/v1/analyses", "/api/v1/analyses", "{not json");
  await call("POST", "/api/v1/analyses", "/api/v1/analyses", "x", { "Content-Type": "text/plain" });
  const short = readFileSync(root + "data/samples/winter_gait.csv", "utf8").split("\n").slice(0, 20).join("\n");
  await call("POST", "/api/v1/analyses", "/api/v1/analyses", { subject, kinematics: { format: "csv", text: short } });
  await call("PUT", "/api/v1/analyses", "/api/v1/analyses", {});
  // A C3D trial: markers and force plates from one binary file.
  const c3d = readFileSync(root + "data/samples/winter_gait.c3d").toString("base64");
  await call("POST", "/api/v1/analyses", "/api/v1/analyses", {
    subject, kinematics: { format: "c3d", data_base64: c3d }, grf: { format: "c3d" }, options: { fit: { method: "none" } } });
  await call("POST", "/api/v1/analyses", "/api/v1/analyses", {
    subject, kinematics: { format: "c3d", data_base64: c3d.slice(0, 4000) } });
  for (const p of ["/api/v1/analyses/inverse_dynamics.sto", "/api/v1/analyses/external_loads.sto",
                   "/api/v1/analyses/result.csv"]) {
    await call("POST", p, p, { subject, options: { fit: { method: "none" } } });
    await call("POST", p, p, { subject: { height_m: 1.65, mass_kg: -3 } });
  }
  // Jobs: a quick one to the end, a long one cancelled.
  const quick = await call("POST", "/api/v1/jobs", "/api/v1/jobs", { subject, options: { fit: { method: "hybrid" } } });
  for (let i = 0; i < 400; i++) {
    const r = await call("GET", `/api/v1/jobs/${quick.body.id}`, "/api/v1/jobs/{id}");
    if (r.body.status === "done") break;
    await new Promise((r) => setTimeout(r, 50));
  }
  const jobFiles = ["inverse_dynamics.sto", "external_loads.sto", "result.csv"];
  for (const f of jobFiles) await call("GET", `/api/v1/jobs/${quick.body.id}/${f}`, `/api/v1/jobs/{id}/${f}`);
  await call("GET", `/api/v1/jobs/${quick.body.id}`, "/api/v1/jobs/{id}", undefined, { Accept: "text/csv" });
  const long = await call("POST", "/api/v1/jobs", "/api/v1/jobs", { subject, options: { fit: { method: "ga", max_evaluations: 5000000 } } });
  await new Promise((r) => setTimeout(r, 300));
  await call("GET", `/api/v1/jobs/${long.body.id}`, "/api/v1/jobs/{id}");
  for (const f of jobFiles) {
    await call("GET", `/api/v1/jobs/${long.body.id}/${f}`, `/api/v1/jobs/{id}/${f}`);
    await call("GET", `/api/v1/jobs/no-such-job/${f}`, `/api/v1/jobs/{id}/${f}`);
  }
  await call("DELETE", `/api/v1/jobs/${long.body.id}`, "/api/v1/jobs/{id}");
  await call("GET", "/api/v1/jobs/no-such-job", "/api/v1/jobs/{id}");
  await call("DELETE", "/api/v1/jobs/no-such-job", "/api/v1/jobs/{id}");
  for (const p of ["/api/v1/reference", "/api/v1/openapi.json", "/healthz", "/readyz", "/metrics"]) {
    await call("GET", p, p);
    await call("OPTIONS", p, p);
  }
  await call("OPTIONS", "/api/v1/analyses", "/api/v1/analyses");
  await call("OPTIONS", "/api/v1/jobs", "/api/v1/jobs");
  await call("OPTIONS", `/api/v1/jobs/${long.body.id}`, "/api/v1/jobs/{id}");
  await call("POST", "/healthz", "/healthz");
});

after(() => server?.kill("SIGTERM"));

test("every endpoint was called and answered", () => {
  const called = new Set(seen.map(([p, m]) => `${m} ${p}`));
  for (const [path, ops] of Object.entries(doc.paths))
    for (const m of Object.keys(ops).filter((k) => k !== "parameters"))
      assert.ok(called.has(`${m} ${path}`), `${m} ${path} not called`);
  const statuses = seen.map(([p, m, s]) => `${m} ${p} ${s}`);
  for (const expected of ["post /api/v1/analyses 200", "post /api/v1/analyses 400", "post /api/v1/analyses 415",
    "post /api/v1/analyses 422", "put /api/v1/analyses 405", "post /api/v1/jobs 202", "get /api/v1/jobs/{id} 200",
    "delete /api/v1/jobs/{id} 202", "get /api/v1/jobs/{id} 404", "get /readyz 200", "post /healthz 405",
    "get /api/v1/jobs/{id}/inverse_dynamics.sto 200", "get /api/v1/jobs/{id}/inverse_dynamics.sto 409",
    "get /api/v1/jobs/{id}/result.csv 404"])
    assert.ok(statuses.includes(expected), `${expected} in ${statuses.join(", ")}`);
  const done = seen.find(([p, m, s, t, b]) => p === "/api/v1/jobs/{id}" && b?.status === "done");
  assert.ok(done, "a job answered done with its result");
  const csv = seen.find(([p, m, s, t]) => p === "/api/v1/jobs/{id}" && s === 200 && t === "text/csv");
  assert.ok(csv && csv[4].startsWith("#"), "Accept: text/csv on a done job gives its result.csv");
  const c3d = seen.find(([p, m, s, t, b]) => p === "/api/v1/analyses" && s === 200 && b?.kinematics?.lab_axes);
  assert.equal(c3d?.[4].kinematics.lab_axes, "forward +Y, up +Z");
  assert.ok(statuses.includes("post /api/v1/analyses 422"), "a truncated C3D is a 422");
});

test("every real answer matches the OpenAPI document", () => {
  const failures = [];
  for (const [path, method, status, type, body] of seen) {
    const method405 = status === 405 ? (doc.paths[path][method] ? method : Object.keys(doc.paths[path]).find((k) => k !== "parameters" && k !== "options")) : method;
    const errors = errorsOf(path, method405, status, body, type || "application/json");
    if (errors.length) failures.push(`${method} ${path} ${status}: ${errors.slice(0, 5).join("; ")}`);
  }
  assert.deepEqual(failures, []);
});

test("the served document is server/openapi.json, with a license and an operationId everywhere", () => {
  const served = seen.find(([p, m, s]) => p === "/api/v1/openapi.json" && m === "get" && s === 200)[4];
  assert.deepEqual(served, doc);
  assert.ok(doc.info.license?.name);
  const ids = [];
  for (const ops of Object.values(doc.paths))
    for (const [m, op] of Object.entries(ops)) if (m !== "parameters") ids.push(op.operationId);
  assert.ok(ids.every(Boolean), "every operation has an operationId");
  assert.equal(new Set(ids).size, ids.length, "operationIds are unique");
});

test("every required name has a typed property definition", () => {
  const bad = [];
  (function walk(node, at) {
    if (Array.isArray(node)) return node.forEach((v, i) => walk(v, `${at}/${i}`));
    if (!node || typeof node !== "object") return;
    for (const r of Array.isArray(node.required) ? node.required : [])
      if (!node.properties?.[r]) bad.push(`${at}: required ${r} without a property`);
    if (at.endsWith("/properties") === false && /\/properties\/[^/]+$/.test(at) &&
        !["type", "$ref", "oneOf", "anyOf", "allOf"].some((k) => k in node))
      bad.push(`${at}: untyped property`);
    for (const [k, v] of Object.entries(node)) if (k !== "example") walk(v, `${at}/${k}`);
  })(doc, "#");
  assert.deepEqual(bad, []);
});

test("deliberately wrong answers fail the same validation", () => {
  const real = seen.find(([p, m, s]) => p === "/api/v1/analyses" && m === "post" && s === 200)[4];
  const wrongK = structuredClone(real);
  wrongK.stiffness.recommended_k_nm_per_rad = "seven";
  assert.match(errorsOf("/api/v1/analyses", "post", 200, wrongK).join(), /recommended_k_nm_per_rad must be number/);
  const noMoments = structuredClone(real);
  delete noMoments.moments;
  assert.match(errorsOf("/api/v1/analyses", "post", 200, noMoments).join(), /must have required property 'moments'/);
  const job = structuredClone(seen.find(([p, m, s]) => p === "/api/v1/jobs" && s === 202)[4]);
  job.status = "finished";
  assert.match(errorsOf("/api/v1/jobs/{id}", "get", 200, job).join(), /must be equal to one of the allowed values/);
  assert.match(errorsOf("/api/v1/jobs/{id}", "get", 200, { error: { code: 3 } }).join(), /must have required property/);
  assert.match(errorsOf("/api/v1/analyses", "post", 418, {}).join(), /not documented/);
});
