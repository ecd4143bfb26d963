// Checks Kubernetes manifests against the API's schemas (kubernetes-models, from the Kubernetes
// OpenAPI definitions): every document of every file must be a known kind that validates.
//   node tools/check_kubernetes.mjs deploy/kubernetes/*.yaml
// Exit 1 naming the file, the document, the kind and the schema's complaint.
import { readFileSync } from 'node:fs';
import { parseAllDocuments } from 'yaml';

// kubernetes-models is ESM only; this file lives in tools/, beside its node_modules.
const kinds = {
  'v1/ConfigMap': async () => (await import('kubernetes-models/v1/ConfigMap')).ConfigMap,
  'v1/Service': async () => (await import('kubernetes-models/v1/Service')).Service,
  'v1/Secret': async () => (await import('kubernetes-models/v1/Secret')).Secret,
  'v1/PersistentVolumeClaim': async () => (await import('kubernetes-models/v1/PersistentVolumeClaim')).PersistentVolumeClaim,
  'apps/v1/StatefulSet': async () => (await import('kubernetes-models/apps/v1/StatefulSet')).StatefulSet,
  'apps/v1/Deployment': async () => (await import('kubernetes-models/apps/v1/Deployment')).Deployment,
};

let bad = 0, checked = 0;
for (const file of process.argv.slice(2)) {
  const docs = parseAllDocuments(readFileSync(file, 'utf8'));
  for (const [i, doc] of docs.entries()) {
    const where = `${file}, document ${i + 1}`;
    if (doc.errors.length) {
      ++bad;
      console.error(`${where}: not YAML: ${doc.errors[0].message}`);
      continue;
    }
    const obj = doc.toJS();
    if (!obj) continue;
    const kind = `${obj.apiVersion}/${obj.kind}`;
    if (!kinds[kind]) {
      ++bad;
      console.error(`${where}: kind ${kind} is not one this check knows (${Object.keys(kinds).join(', ')})`);
      continue;
    }
    try {
      const Model = await kinds[kind]();
      new Model(obj).validate();
      ++checked;
    } catch (e) {
      ++bad;
      console.error(`${where} (${kind} ${obj.metadata?.name ?? ''}): ${e.message}`);
    }
  }
}
if (!checked && !bad) (bad = 1), console.error('no manifest given');
console.log(`${checked} manifest(s) valid, ${bad} invalid`);
process.exit(bad ? 1 : 0);
