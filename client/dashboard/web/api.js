// The gateway's HTTP API from the page: JSON calls and Server-Sent Event
// streams read with fetch (so the session's bearer token can ride along as
// an Authorization header, which EventSource cannot send). Aborting a
// stream's AbortSignal closes its connection; the gateway then cancels the
// gRPC call.

const TOKEN_KEY = "swingplate.token";

export function sessionToken() { return sessionStorage.getItem(TOKEN_KEY) || ""; }
export function setSessionToken(token) {
  if (token) sessionStorage.setItem(TOKEN_KEY, token); else sessionStorage.removeItem(TOKEN_KEY);
}

function headers(json) {
  const h = {};
  if (json) h["Content-Type"] = "application/json";
  const token = sessionToken();
  if (token) h["Authorization"] = "Bearer " + token;
  return h;
}

// An HTTP or gRPC failure: code (gRPC code name), message, field violations.
export class ApiError extends Error {
  constructor(httpStatus, body) {
    const e = (body && body.error) || {};
    super(e.message || `HTTP ${httpStatus}`);
    this.httpStatus = httpStatus;
    this.code = e.code || "UNKNOWN";
    this.fieldViolations = e.field_violations || [];
    this.quotaViolations = e.quota_violations || [];
  }
}

async function failure(response) {
  let body = null;
  try { body = await response.json(); } catch (_) { /* not JSON */ }
  return new ApiError(response.status, body);
}

export async function getJson(path) {
  const response = await fetch(path, { headers: headers(false) });
  if (!response.ok) throw await failure(response);
  return response.json();
}

export async function postJson(path, body) {
  const response = await fetch(path, { method: "POST", headers: headers(true), body: JSON.stringify(body) });
  if (!response.ok) throw await failure(response);
  return response.json();
}

export async function getBlob(path) {
  const response = await fetch(path, { headers: headers(false) });
  if (!response.ok) throw await failure(response);
  return response.blob();
}

// Reads an event stream; calls onEvent(name, data, id) per event (data parsed
// as JSON). Resolves at the stream's "end" event, rejects with ApiError on an
// "error" event or a failed request, and with an AbortError when aborted.
export async function stream(path, { body, signal, onEvent }) {
  const init = { method: body === undefined ? "GET" : "POST", headers: headers(body !== undefined), signal };
  if (body !== undefined) init.body = JSON.stringify(body);
  const response = await fetch(path, init);
  if (!response.ok) throw await failure(response);
  const reader = response.body.getReader();
  const decoder = new TextDecoder();
  let buffer = "", searched = 0;
  for (;;) {
    const { value, done } = await reader.read();
    if (done) throw new ApiError(502, { error: { code: "UNAVAILABLE", message: "the stream ended early" } });
    buffer += decoder.decode(value, { stream: true });
    let cut;
    // Search only the new text (an event may arrive in many reads).
    while ((cut = buffer.indexOf("\n\n", Math.max(0, searched - 1))) >= 0) {
      const event = parseEvent(buffer.slice(0, cut));
      buffer = buffer.slice(cut + 2);
      searched = 0;
      if (!event) continue;
      if (event.name === "error") throw new ApiError(200, event.data);
      if (event.name === "end") return;
      onEvent(event.name, event.data, event.id);
    }
    searched = buffer.length;
  }
}

function parseEvent(text) {
  let name = "message", id = null;
  const data = [];
  for (const line of text.split("\n")) {
    if (line.startsWith(":")) continue;
    const colon = line.indexOf(":");
    const field = colon < 0 ? line : line.slice(0, colon);
    let value = colon < 0 ? "" : line.slice(colon + 1);
    if (value.startsWith(" ")) value = value.slice(1);
    if (field === "event") name = value;
    else if (field === "data") data.push(value);
    else if (field === "id") id = value;
  }
  if (data.length === 0) return null;
  return { name, id, data: JSON.parse(data.join("\n")) };
}
