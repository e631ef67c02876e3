// Prints the code-shape figures the project holds itself to: functions in src/ longer than 80
// lines, files over 400 lines outside src/math and data tables. `--check` exits 1 when any is over.
// Usage: node scripts/code-shape.mjs [--check] [--all]   (--all lists every function over 40 lines)
import fs from 'node:fs';
import path from 'node:path';
import ts from 'typescript';

export const MAX_FUNCTION_LINES = 80;
export const MAX_FILE_LINES = 400;
/** Files allowed to run longer: one-module-per-type math (as gl-matrix) and data tables. */
const LONG_FILE_OK = [/^src\/math\//, /^src\/exercises\/problems-data\.ts$/, /\.data\.ts$/];

function walk(dir) {
  return fs.readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const p = path.join(dir, e.name);
    return e.isDirectory() ? walk(p) : /\.(ts|mts|css)$/.test(e.name) && !e.name.endsWith('.d.ts') ? [p] : [];
  });
}

/** Every function-like node of `file` with its name and line count. */
export function functionsOf(file, text) {
  const sf = ts.createSourceFile(file, text, ts.ScriptTarget.Latest, true);
  const out = [];
  const nameOf = (n) => {
    if (n.name && ts.isIdentifier(n.name)) return n.name.text;
    const p = n.parent;
    if (p && ts.isVariableDeclaration(p) && ts.isIdentifier(p.name)) return p.name.text;
    if (p && ts.isPropertyAssignment(p) && p.name && ts.isIdentifier(p.name)) return p.name.text;
    if (p && ts.isPropertyDeclaration(p) && ts.isIdentifier(p.name)) return p.name.text;
    return '(anonymous)';
  };
  const visit = (n) => {
    if (ts.isFunctionLike(n) && 'body' in n && n.body) {
      const start = sf.getLineAndCharacterOfPosition(n.getStart(sf)).line + 1;
      const end = sf.getLineAndCharacterOfPosition(n.getEnd()).line + 1;
      out.push({ name: nameOf(n), line: start, lines: end - start + 1 });
    }
    ts.forEachChild(n, visit);
  };
  visit(sf);
  return out;
}

/** The figures for the tree under `root`. */
export function codeShape(root = '.') {
  const files = walk(path.join(root, 'src')).map((f) => path.relative(root, f).split(path.sep).join('/'));
  const longFunctions = [];
  const longFiles = [];
  const all = [];
  for (const f of files) {
    const text = fs.readFileSync(path.join(root, f), 'utf8');
    const lines = text.split('\n').length - (text.endsWith('\n') ? 1 : 0);
    if (lines > MAX_FILE_LINES && !LONG_FILE_OK.some((r) => r.test(f))) longFiles.push({ file: f, lines });
    if (!f.endsWith('.css')) {
      for (const fn of functionsOf(f, text)) {
        all.push({ file: f, ...fn });
        if (fn.lines > MAX_FUNCTION_LINES) longFunctions.push({ file: f, ...fn });
      }
    }
  }
  return { files: files.length, functions: all, longFunctions, longFiles };
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const { files, functions, longFunctions, longFiles } = codeShape();
  const top = [...functions].sort((a, b) => b.lines - a.lines);
  console.log(
    `${files} files in src/, ${functions.length} functions; longest: ${top[0]?.lines ?? 0} lines (${top[0]?.file}:${top[0]?.line} ${top[0]?.name})`,
  );
  console.log(`functions over ${MAX_FUNCTION_LINES} lines: ${longFunctions.length}`);
  for (const f of longFunctions.sort((a, b) => b.lines - a.lines)) console.log(`  ${f.lines}\t${f.file}:${f.line}\t${f.name}`);
  if (process.argv.includes('--all'))
    for (const f of top.filter((x) => x.lines > 40 && x.lines <= MAX_FUNCTION_LINES))
      console.log(`  (${f.lines})\t${f.file}:${f.line}\t${f.name}`);
  console.log(`files over ${MAX_FILE_LINES} lines (outside src/math and data tables): ${longFiles.length}`);
  for (const f of longFiles.sort((a, b) => b.lines - a.lines)) console.log(`  ${f.lines}\t${f.file}`);
  if (process.argv.includes('--check') && (longFunctions.length || longFiles.length)) process.exit(1);
}
