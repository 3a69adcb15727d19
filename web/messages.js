// Text from a file, shown on the page: a reader's message may quote what it found, and what
// it found may be binary. Control characters are written as \xNN, a byte that was not UTF-8
// (the replacement character U+FFFD) as \ufffd, a quote longer than QUOTE_CHARS is cut and a
// message longer than MESSAGE_CHARS too, so that what is shown is short, readable and never
// the raw bytes.
const QUOTE_CHARS = 24;
const MESSAGE_CHARS = 300;
// C0 and C1 controls (but \t and \n), DEL, and U+FFFD.
const NOT_TEXT = /[\x00-\x08\x0b-\x1f\x7f-\x9f\ufffd]/;

const escapeChar = (c) => {
  const code = c.codePointAt(0);
  if (code === 0xfffd) return '\\ufffd';
  return `\\x${code.toString(16).padStart(2, '0')}`;
};

// Escapes one piece of text; newlines and tabs of a multi-line message stay.
function escapeText(text) {
  return text.replace(new RegExp(NOT_TEXT.source, 'g'), escapeChar);
}

function cut(text, limit) {
  const chars = [...text];
  return chars.length > limit ? `${chars.slice(0, limit).join('')}…` : text;
}

export function safeMessage(text) {
  text = String(text ?? '');
  // A quoted piece that holds something not text ("found '<bytes>'") becomes a short,
  // escaped quote that says how long it was. The quote may be unclosed (a message cut short).
  const quoted = text.replace(/'([^']*)('|$)/g, (whole, inner) => {
    if (!NOT_TEXT.test(inner)) return whole;
    return `'${escapeText(cut(inner, QUOTE_CHARS))}' (${[...inner].length} characters, not text)`;
  });
  return cut(escapeText(quoted), MESSAGE_CHARS);
}
