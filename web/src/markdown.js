// Lesson markdown: markdown-it plus math in $…$ (inline) and $$…$$ (display), typeset by KaTeX.
// Two rules: an inline rule that sees both delimiters inside a paragraph (lesson text often writes
// "… cost,\n$$ … $$ …" within one paragraph), and a block rule for a $$ … $$ that starts a line
// and ends a line, so that math lines looking like markdown (a leading "-" or "+") stay math.
import MarkdownIt from 'markdown-it';
import katex from 'katex';

const DOLLAR = 0x24;

function isEscaped(src, pos, start) {
  let n = 0;
  for (let j = pos - 1; j >= start && src.charCodeAt(j) === 0x5c; j--) n++;
  return n % 2 === 1;
}

function findClose(src, from, delim, limit) {
  let pos = from;
  for (;;) {
    const at = src.indexOf(delim, pos);
    if (at < 0 || at >= limit) return -1;
    if (!isEscaped(src, at, from)) return at;
    pos = at + 1;
  }
}

function mathInline(state, silent) {
  const src = state.src;
  const start = state.pos;
  if (src.charCodeAt(start) !== DOLLAR) return false;
  const display = src.charCodeAt(start + 1) === DOLLAR;
  const delim = display ? '$$' : '$';
  const from = start + delim.length;
  const close = findClose(src, from, delim, state.posMax);
  if (close < 0 || close === from) return false;
  const content = src.slice(from, close);
  if (!display) {
    // "$5 and $6" is not math: no space just inside the delimiters, no digit right after.
    if (/^\s/.test(content) || /\s$/.test(content)) return false;
    const next = src.charCodeAt(close + 1);
    if (next >= 0x30 && next <= 0x39) return false;
  }
  if (!silent) {
    const token = state.push(display ? 'math_display' : 'math_inline', 'math', 0);
    token.content = content;
    token.markup = delim;
  }
  state.pos = close + delim.length;
  return true;
}

function mathBlock(state, startLine, endLine, silent) {
  let pos = state.bMarks[startLine] + state.tShift[startLine];
  let max = state.eMarks[startLine];
  if (state.sCount[startLine] - state.blkIndent >= 4) return false;
  if (pos + 2 > max || state.src.slice(pos, pos + 2) !== '$$') return false;
  pos += 2;
  let firstLine = state.src.slice(pos, max);
  let lastLine = '';
  let next = startLine;
  let found = false;
  if (firstLine.includes('$$')) {
    if (!firstLine.trimEnd().endsWith('$$')) return false; // "$$a$$ and text": inline
    firstLine = firstLine.trimEnd().slice(0, -2);
    found = true;
  }
  while (!found) {
    next++;
    if (next >= endLine) return false; // unclosed: let the inline rule (or text) have it
    pos = state.bMarks[next] + state.tShift[next];
    max = state.eMarks[next];
    if (pos < max && state.sCount[next] < state.blkIndent) return false;
    const line = state.src.slice(pos, max).trimEnd();
    if (line.endsWith('$$')) {
      lastLine = line.slice(0, -2);
      found = true;
    } else if (line.includes('$$')) {
      return false; // text after the closing $$: an inline matter
    }
  }
  if (silent) return true;
  state.line = next + 1;
  const token = state.push('math_block', 'math', 0);
  token.block = true;
  const middle = next > startLine + 1 ? state.getLines(startLine + 1, next, state.tShift[startLine], true) : '';
  token.content = [firstLine, middle, lastLine].filter((s) => s.trim() !== '').join('\n');
  token.map = [startLine, state.line];
  token.markup = '$$';
  return true;
}

const katexOptions = { throwOnError: false, strict: 'ignore', output: 'htmlAndMathml' };

function typeset(tex, displayMode) {
  try {
    return katex.renderToString(tex, { ...katexOptions, displayMode });
  } catch (err) {
    const escape = (s) => s.replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);
    return `<code class="math-error" title="${escape(String(err.message))}">${escape(tex)}</code>`;
  }
}

export function mathPlugin(md) {
  md.inline.ruler.before('escape', 'math_inline', mathInline);
  md.block.ruler.before('paragraph', 'math_block', mathBlock, {
    alt: ['paragraph', 'reference', 'blockquote', 'list'],
  });
  md.renderer.rules.math_inline = (tokens, idx) => typeset(tokens[idx].content, false);
  md.renderer.rules.math_display = (tokens, idx) => typeset(tokens[idx].content, true);
  md.renderer.rules.math_block = (tokens, idx) =>
    `<div class="math-block">${typeset(tokens[idx].content, true)}</div>\n`;
}

const md = new MarkdownIt({ html: false, linkify: false, typographer: false }).use(mathPlugin);

// Links in lesson text open outside the viewer.
const defaultLinkOpen =
  md.renderer.rules.link_open ?? ((tokens, idx, options, env, self) => self.renderToken(tokens, idx, options));
md.renderer.rules.link_open = (tokens, idx, options, env, self) => {
  tokens[idx].attrSet('target', '_blank');
  tokens[idx].attrSet('rel', 'noopener');
  return defaultLinkOpen(tokens, idx, options, env, self);
};

export function renderMarkdown(text) {
  return md.render(text ?? '');
}

// A figure's text as the lesson prints it: TeX (e.g. `2.2\cdot10^{-3}`, `\tfrac14`) typeset inline,
// words ("one", "does not converge") as they are.
export function renderFigureText(text) {
  const t = String(text ?? '');
  if (!/[\\^_{}]/.test(t)) return null;
  return katex.renderToString(t, { throwOnError: false, output: 'html' });
}
