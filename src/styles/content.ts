// The content stylesheet (KaTeX, code listings) as a module: whatever shows formulas or code
// imports it — the slide content chunks, the scene runtime, the exercise cards — so it loads
// with the first of them and never before the first paint.
import './content.css';
