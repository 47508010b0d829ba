// Validates glTF files with Khronos' glTF-Validator; prints one JSON line per
// file: {"file", "errors", "warnings", "infos", "messages": [...the errors
// and warnings], "info": {vertexCount, drawCallCount, ...}}. Exit 1 if any
// file has an error. Usage: node validate.mjs FILE...
import fs from 'node:fs';
import path from 'node:path';
import validator from 'gltf-validator';

let failed = false;
for (const file of process.argv.slice(2)) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 100,
    externalResourceFunction: (uri) => Promise.reject(new Error(`external resource ${uri} not expected`)),
  });
  const issues = report.issues;
  const messages = issues.messages.filter((m) => m.severity <= 1).map((m) => `${m.code} ${m.pointer ?? ''}: ${m.message}`);
  console.log(JSON.stringify({
    file,
    errors: issues.numErrors,
    warnings: issues.numWarnings,
    infos: issues.numInfos,
    messages,
    info: report.info ? {
      vertexCount: report.info.totalVertexCount,
      triangleCount: report.info.totalTriangleCount,
      drawCallCount: report.info.drawCallCount,
    } : null,
  }));
  if (issues.numErrors > 0) failed = true;
}
process.exit(failed ? 1 : 0);
