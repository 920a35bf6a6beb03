// The page's two links to armbench serve: the JSON API (fetch) and the live stream (the Foxglove
// WebSocket protocol through @foxglove/ws-protocol's client, every advertised channel subscribed).
// A token given to the page as ?token=... is passed on (Authorization header, ?token= on the socket).
import { FoxgloveClient } from "@foxglove/ws-protocol";

const token = new URLSearchParams(location.search).get("token");

export async function api(path, body) {
  const headers = { "Content-Type": "application/json" };
  if (token) headers.Authorization = `Bearer ${token}`;
  const res = await fetch(path, body === undefined ? { headers } : { method: "POST", headers, body: JSON.stringify(body) });
  const json = await res.json();
  return { ok: res.ok, status: res.status, json };
}

export function withToken(url) {
  return token ? `${url}${url.includes("?") ? "&" : "?"}token=${encodeURIComponent(token)}` : url;
}

/// Calls handlers[topic](payload) for every message; onState(connected) on open / close.
export function connectStream(handlers, onState) {
  const url = withToken(`ws://${location.host}/`);
  const client = new FoxgloveClient({ ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
  const topicOf = new Map();
  const decoder = new TextDecoder();
  client.on("open", () => onState(true));
  client.on("close", () => { onState(false); setTimeout(() => connectStream(handlers, onState), 1000); });
  client.on("advertise", (channels) => {
    for (const ch of channels) topicOf.set(client.subscribe(ch.id), ch.topic);
  });
  client.on("message", ({ subscriptionId, data }) => {
    const topic = topicOf.get(subscriptionId);
    const handler = handlers[topic];
    if (handler) handler(JSON.parse(decoder.decode(data)));
  });
  client.on("status", (s) => console.warn("server status", s.message));
  return client;
}
