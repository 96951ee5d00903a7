// Shared helpers of the Node tests: a free loopback port, a strata process that says "ready",
// a Foxglove client (the Foxglove project's own) and waiting with a deadline.
import { spawn } from "node:child_process";
import net from "node:net";
import wsProtocol from "@foxglove/ws-protocol";
import WebSocket from "ws";

const { FoxgloveClient } = wsProtocol;

export const strata = process.env.STRATA_CLI;
export const sourceDir = process.env.STRATA_SOURCE_DIR;
// ASan builds and a loaded machine are slow: every wait is generous.
export const slow = Number(process.env.STRATA_TEST_TIME_SCALE ?? "1");

export function freePort() {
  return new Promise((resolve, reject) => {
    const server = net.createServer();
    server.on("error", reject);
    server.listen(0, "127.0.0.1", () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
  });
}

/** Starts `strata ARGS` and resolves once it printed "ready"; rejects if it exits first. */
export function startStrata(args, { timeoutMs = 120000 } = {}) {
  const child = spawn(strata, args, { stdio: ["ignore", "pipe", "pipe"] });
  child.stderrText = "";
  child.stdoutText = "";
  child.stderr.on("data", (chunk) => (child.stderrText += chunk));
  const ready = new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`no "ready" from strata ${args.join(" ")} in ${timeoutMs} ms:\n${child.stderrText}`)), timeoutMs * slow);
    child.stdout.on("data", (chunk) => {
      child.stdoutText += chunk;
      if (child.stdoutText.split("\n").includes("ready")) {
        clearTimeout(timer);
        resolve(child);
      }
    });
    child.on("exit", (code) => {
      clearTimeout(timer);
      reject(new Error(`strata ${args.join(" ")} exited with ${code} before "ready":\n${child.stderrText}`));
    });
  });
  return { child, ready };
}

export function exited(child) {
  if (child.exitCode !== null) return Promise.resolve(child.exitCode);
  return new Promise((resolve) => child.on("exit", (code) => resolve(code)));
}

/** Resolves with `check()`'s first truthy value, polling; rejects after `timeoutMs`. */
export async function waitFor(what, check, timeoutMs = 60000) {
  const deadline = Date.now() + timeoutMs * slow;
  for (;;) {
    const value = check();
    if (value) return value;
    if (Date.now() > deadline) throw new Error(`timed out waiting for ${what}`);
    await new Promise((resolve) => setTimeout(resolve, 20));
  }
}

/**
 * A Foxglove client on ws://127.0.0.1:PORT that subscribes to every advertised channel and keeps
 * what arrives: channels by topic, decoded JSON messages by topic.
 */
export async function connectViewer(port) {
  const ws = new WebSocket(`ws://127.0.0.1:${port}`, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  const client = new FoxgloveClient({ ws });
  const viewer = { client, ws, serverInfo: null, channels: new Map(), messages: new Map(), statuses: [] };
  const bySubscription = new Map();
  client.on("serverInfo", (info) => (viewer.serverInfo = info));
  client.on("status", (status) => viewer.statuses.push(status));
  client.on("advertise", (channels) => {
    for (const channel of channels) {
      viewer.channels.set(channel.topic, channel);
      bySubscription.set(client.subscribe(channel.id), channel.topic);
    }
  });
  client.on("message", ({ subscriptionId, timestamp, data }) => {
    const topic = bySubscription.get(subscriptionId);
    const text = new TextDecoder().decode(data);
    if (!viewer.messages.has(topic)) viewer.messages.set(topic, []);
    viewer.messages.get(topic).push({ timestamp, message: JSON.parse(text) });
  });
  await waitFor("the server's channels", () => viewer.channels.size > 0, 30000);
  viewer.received = (topic) => viewer.messages.get(topic) ?? [];
  viewer.close = () => client.close();
  return viewer;
}

/**
 * A client that subscribes to every channel over a raw socket and then never reads again: its
 * frames pile up in the server's queue for it (which must drop them, never wait).
 */
export function connectStalledClient(port, channelIds) {
  return new Promise((resolve, reject) => {
    const socket = net.connect(port, "127.0.0.1");
    socket.on("error", reject);
    socket.on("connect", () => {
      socket.write(
        "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n" +
          "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n" +
          `Sec-WebSocket-Protocol: ${FoxgloveClient.SUPPORTED_SUBPROTOCOL}\r\n\r\n`);
      const subscribe = JSON.stringify({
        op: "subscribe",
        subscriptions: channelIds.map((channelId, i) => ({ id: 1000 + i, channelId })),
      });
      socket.write(maskedTextFrame(subscribe));
      socket.once("data", () => {
        socket.pause(); // from now on nothing is read
        resolve(socket);
      });
    });
  });
}

function maskedTextFrame(text) {
  const payload = Buffer.from(text);
  const header = payload.length < 126 ? Buffer.from([0x81, 0x80 | payload.length])
    : Buffer.from([0x81, 0x80 | 126, payload.length >> 8, payload.length & 0xff]);
  const mask = Buffer.from([1, 2, 3, 4]);
  const masked = Buffer.from(payload.map((byte, i) => byte ^ mask[i % 4]));
  return Buffer.concat([header, mask, masked]);
}

/** A random-access file for @mcap/core's indexed reader. */
export async function fileReadable(path) {
  const { open } = await import("node:fs/promises");
  const handle = await open(path, "r");
  const { size } = await handle.stat();
  return {
    handle,
    size: async () => BigInt(size),
    read: async (offset, length) => {
      const buffer = Buffer.alloc(Number(length));
      await handle.read(buffer, 0, Number(length), Number(offset));
      return new Uint8Array(buffer.buffer, buffer.byteOffset, buffer.byteLength);
    },
  };
}
