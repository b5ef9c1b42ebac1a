// deploy/*.yaml against the Kubernetes API schemas (kubernetes-models, pinned in package.json:
// its validators are compiled from the Kubernetes OpenAPI definitions), the Pod Security Standards
// "restricted" fields on every pod, and deliberately broken copies that must fail.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { parseAllDocuments } from "yaml";

const deploy = fileURLToPath(new URL("../../deploy/", import.meta.url));
const manifests = ["kubernetes.yaml", "kubernetes-redis.yaml"];
const load = (text) => parseAllDocuments(text).map((d) => d.toJS());
const read = (name) => readFileSync(deploy + name, "utf8");

// The schema of apiVersion/kind, e.g. apps/v1 Deployment -> kubernetes-models/apps/v1/Deployment.
async function schemaErrors(doc) {
  let Model;
  try {
    Model = (await import(`kubernetes-models/${doc.apiVersion}/${doc.kind}`))[doc.kind];
  } catch {
    return [`no schema for ${doc.apiVersion} ${doc.kind}`];
  }
  try {
    new Model(doc).validate();
    return [];
  } catch (e) {
    return [`${doc.kind} ${doc.metadata?.name}: ${e.message}`];
  }
}

// What the Pod Security Standards' restricted level asks of a pod.
function restrictedErrors(doc) {
  if (doc.kind !== "Deployment") return [];
  const pod = doc.spec.template.spec;
  const where = `${doc.metadata.name}`;
  const errors = [];
  const podCtx = pod.securityContext ?? {};
  if (podCtx.seccompProfile?.type !== "RuntimeDefault") errors.push(`${where}: seccomp RuntimeDefault`);
  if (pod.hostNetwork || pod.hostPID || pod.hostIPC) errors.push(`${where}: host namespaces`);
  for (const c of [...pod.containers, ...(pod.initContainers ?? [])]) {
    const ctx = c.securityContext ?? {};
    const at = `${where}/${c.name}`;
    if (!(ctx.runAsNonRoot ?? podCtx.runAsNonRoot)) errors.push(`${at}: runAsNonRoot`);
    if ((ctx.runAsUser ?? podCtx.runAsUser) === 0) errors.push(`${at}: runAsUser 0`);
    if (ctx.allowPrivilegeEscalation !== false) errors.push(`${at}: allowPrivilegeEscalation false`);
    if (ctx.privileged) errors.push(`${at}: privileged`);
    if (!(ctx.capabilities?.drop ?? []).includes("ALL")) errors.push(`${at}: capabilities drop ALL`);
    if ((ctx.capabilities?.add ?? []).some((a) => a !== "NET_BIND_SERVICE")) errors.push(`${at}: capabilities add`);
    if (ctx.readOnlyRootFilesystem !== true) errors.push(`${at}: readOnlyRootFilesystem`);
    if (!c.resources?.limits?.cpu || !c.resources?.limits?.memory || !c.resources?.requests?.cpu)
      errors.push(`${at}: resources`);
    if (!c.readinessProbe || !c.livenessProbe) errors.push(`${at}: probes`);
    if (!c.imagePullPolicy) errors.push(`${at}: imagePullPolicy`);
  }
  for (const v of pod.volumes ?? []) if (v.hostPath) errors.push(`${where}: hostPath volume ${v.name}`);
  return errors;
}

async function allErrors(docs) {
  const errors = [];
  for (const d of docs) errors.push(...(await schemaErrors(d)), ...restrictedErrors(d));
  return errors;
}

for (const name of manifests) {
  test(`${name}: every document matches its Kubernetes schema and the restricted level`, async () => {
    const docs = load(read(name));
    assert.ok(docs.length >= 3, "Deployment, Service, HorizontalPodAutoscaler");
    assert.deepEqual(await allErrors(docs), []);
  });

  test(`${name}: the service's probes, image, autoscaler and balancing`, () => {
    const docs = load(read(name));
    const app = docs.find((d) => d.kind === "Deployment" && d.metadata.name === "orthogait");
    const c = app.spec.template.spec.containers[0];
    assert.equal(c.image, "REGISTRY/orthogait:VERSION");
    assert.equal(c.readinessProbe.httpGet.path, "/readyz");
    assert.equal(c.livenessProbe.httpGet.path, "/healthz");
    const mounts = c.volumeMounts.map((m) => m.mountPath);
    assert.ok(mounts.includes("/tmp"), "an emptyDir for /tmp beside the read-only root");
    const svc = docs.find((d) => d.kind === "Service" && d.metadata.name === "orthogait");
    assert.notEqual(svc.spec.sessionAffinity, "ClientIP");
    const hpa = docs.find((d) => d.kind === "HorizontalPodAutoscaler");
    assert.deepEqual(hpa.spec.scaleTargetRef, { apiVersion: "apps/v1", kind: "Deployment", name: "orthogait" });
    assert.ok(hpa.spec.minReplicas >= 2 && hpa.spec.maxReplicas > hpa.spec.minReplicas);
  });
}

test("kubernetes-redis.yaml: the service uses the Redis beside it", () => {
  const docs = load(read("kubernetes-redis.yaml"));
  const app = docs.find((d) => d.kind === "Deployment" && d.metadata.name === "orthogait");
  const args = app.spec.template.spec.containers[0].args.join(" ");
  const redisSvc = docs.find((d) => d.kind === "Service" && d.metadata.name === "orthogait-redis");
  assert.match(args, new RegExp(`--job-store redis://${redisSvc.metadata.name}:${redisSvc.spec.ports[0].port}`));
});

test("a copy with schema errors fails the schema check", async () => {
  const text = read("kubernetes.yaml")
    .replace("containerPort: 8080", 'containerPort: "eight thousand"')
    .replace("minReplicas: 2", "minReplicas: two");
  assert.notEqual(text, read("kubernetes.yaml"));
  const errors = [];
  for (const d of load(text)) errors.push(...(await schemaErrors(d)));
  assert.equal(errors.length, 2, errors.join("\n"));
  assert.match(errors[0], /containerPort must be integer/);
  assert.match(errors[1], /minReplicas must be integer/);
});

test("a copy without the restricted fields fails the restricted check", () => {
  const text = read("kubernetes.yaml")
    .replace("allowPrivilegeEscalation: false", "allowPrivilegeEscalation: true")
    .replace("capabilities: {drop: [ALL]}", "capabilities: {add: [NET_ADMIN]}")
    .replace("seccompProfile: {type: RuntimeDefault}", "seccompProfile: {type: Unconfined}");
  const errors = load(text).flatMap(restrictedErrors);
  for (const what of ["allowPrivilegeEscalation", "drop ALL", "capabilities add", "seccomp"])
    assert.ok(errors.some((e) => e.includes(what)), `${what} in ${errors.join("; ")}`);
});
