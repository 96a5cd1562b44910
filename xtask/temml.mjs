// TeX to MathML for xtask/src/math.rs: reads a JSON array of {tex, display} on stdin and
// writes a JSON array of the same length, each {mathml} or {error}, on stdout. temml is
// the version pinned in package-lock.json. Strict and untrusted: a command temml does not
// know, or one that would need trust (\href, \htmlClass), is an error, never a red
// fallback in the page.
import temml from 'temml';

const chunks = [];
for await (const chunk of process.stdin) chunks.push(chunk);
const formulas = JSON.parse(Buffer.concat(chunks).toString('utf8'));
const out = formulas.map(({ tex, display }) => {
  try {
    const mathml = temml.renderToString(tex, {
      displayMode: display,
      annotate: true,
      throwOnError: true,
      strict: true,
      trust: false,
    });
    return { mathml };
  } catch (e) {
    return { error: String(e.message ?? e) };
  }
});
process.stdout.write(JSON.stringify(out));
