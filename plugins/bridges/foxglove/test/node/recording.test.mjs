// `strata run --record` writes an MCAP file that the MCAP project's own readers accept: every
// channel with its schema, the statistics match the messages, the chunk and message indexes let
// the indexed reader seek; `strata replay --foxglove` plays it into a live view.
import assert from "node:assert/strict";
import { mkdtempSync, readFileSync, readdirSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { test } from "node:test";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { connectViewer, exited, fileReadable, freePort, sourceDir, startStrata, strata, waitFor } from "./support.mjs";
import { spawnSync } from "node:child_process";

const world = join(sourceDir, "plugins/bridges/foxglove/test/worlds/foxglove_goals.yaml");
const expectedTopics = ["/strata/map", "/strata/pose", "/tf", "/strata/velocity", "/strata/plan",
  "/strata/primitive", "/strata/command_log", "/strata/world"];

function recordRun(folder) {
  const file = join(folder, "run.mcap");
  const run = spawnSync(strata, ["run", world, "--goal", "L2 blockInRegion block0 roomIsBlue", "--record", file],
    { encoding: "utf8", timeout: 300000 });
  assert.equal(run.status, 0, `strata run failed:\n${run.stdout}\n${run.stderr}`);
  return file;
}

test("a recorded run reads back with @mcap/core, counts match and seeking works", async () => {
  const folder = mkdtempSync(join(tmpdir(), "strata-mcap-"));
  const file = recordRun(folder);
  assert.deepEqual(readdirSync(folder), ["run.mcap"], "only the finished file is left (no partial one)");

  // The streaming reader checks every record and CRC from the magic to the footer.
  const stream = new McapStreamReader({ validateCrcs: true });
  stream.append(new Uint8Array(readFileSync(file)));
  const counted = new Map();
  let sawFooter = false;
  for (let record; (record = stream.nextRecord());) {
    if (record.type === "Message") counted.set(record.channelId, (counted.get(record.channelId) ?? 0) + 1);
    if (record.type === "Footer") sawFooter = true;
  }
  assert.ok(sawFooter && stream.done(), "the stream reader reached the footer");

  const readable = await fileReadable(file);
  const reader = await McapIndexedReader.Initialize({ readable });
  const topics = [...reader.channelsById.values()].map((channel) => channel.topic);
  assert.deepEqual(topics.sort(), [...expectedTopics].sort());
  for (const channel of reader.channelsById.values()) {
    const schema = reader.schemasById.get(channel.schemaId);
    assert.ok(schema, `channel ${channel.topic} has a schema`);
    assert.equal(schema.encoding, "jsonschema");
    assert.equal(channel.messageEncoding, "json");
    assert.equal(JSON.parse(new TextDecoder().decode(schema.data)).title, schema.name);
  }
  const schemaOf = (topic) => reader.schemasById.get([...reader.channelsById.values()]
    .find((channel) => channel.topic === topic).schemaId).name;
  assert.equal(schemaOf("/strata/map"), "foxglove.SceneUpdate");
  assert.equal(schemaOf("/strata/pose"), "foxglove.PoseInFrame");
  assert.equal(schemaOf("/tf"), "foxglove.FrameTransform");

  // Statistics, the stream's own count and the indexed reader's messages agree, per channel.
  const all = [];
  for await (const message of reader.readMessages()) all.push(message);
  const stats = reader.statistics;
  assert.equal(Number(stats.messageCount), all.length);
  for (const [channelId, count] of stats.channelMessageCounts) {
    assert.equal(Number(count), all.filter((m) => m.channelId === channelId).length);
    assert.equal(Number(count), counted.get(channelId) ?? 0);
  }
  const topicOf = (m) => reader.channelsById.get(m.channelId).topic;
  const poses = all.filter((m) => topicOf(m) === "/strata/pose");
  assert.ok(poses.length >= 10, `a block-moving run has many poses, got ${poses.length}`);
  const log = all.filter((m) => topicOf(m) === "/strata/command_log").map((m) => JSON.parse(new TextDecoder().decode(m.data)));
  const result = log.find((entry) => entry.kind === "result");
  assert.equal(result.status, "succeeded");
  assert.equal(result.goals[0].reached, true);
  assert.ok(all.some((m) => topicOf(m) === "/strata/plan"), "the plan was recorded");
  console.log(`recording: ${all.length} messages in ${reader.chunkIndexes.length} chunks, ${readFileSync(file).length} bytes`);

  // Seeking: from the middle of the run, only later messages come, and fewer of them.
  const middle = (stats.messageStartTime + stats.messageEndTime) / 2n;
  const later = [];
  for await (const message of reader.readMessages({ startTime: middle, topics: ["/strata/pose"] })) later.push(message);
  assert.ok(later.length > 0 && later.length < poses.length, `seek gave ${later.length} of ${poses.length} poses`);
  assert.ok(later.every((m) => m.logTime >= middle));
  await readable.handle.close();
});

test("strata replay plays a recording into a Foxglove live view", async () => {
  const folder = mkdtempSync(join(tmpdir(), "strata-replay-"));
  const file = recordRun(folder);
  const port = await freePort();
  const { child, ready } = startStrata(["replay", file, "--foxglove", `127.0.0.1:${port}`, "--speed", "4", "--quiet"]);
  await ready;
  try {
    const viewer = await connectViewer(port);
    await waitFor("the map from the replay", () => viewer.received("/strata/map").length > 0);
    await waitFor("poses from the replay", () => viewer.received("/strata/pose").length >= 5);
    const map = viewer.received("/strata/map")[0].message;
    assert.ok(map.entities[0].cubes.length > 3, "rooms, walls and doors as cubes");
    viewer.close();
  } finally {
    child.kill("SIGTERM");
    await exited(child);
  }
});

test("a TurtleBot recording holds its odometry and commanded velocity at the body's rate", async () => {
  const folder = mkdtempSync(join(tmpdir(), "strata-mcap-turtlebot-"));
  const file = join(folder, "turtlebot.mcap");
  const turtlebot = join(sourceDir, "plugins/bridges/foxglove/test/worlds/foxglove_turtlebot.yaml");
  const run = spawnSync(strata, ["run", turtlebot, "--goal", "L1 agentInRegion agent0 room1", "--record", file, "--json"],
    { encoding: "utf8", timeout: 600000 });
  assert.equal(run.status, 0, `strata run failed:\n${run.stdout}\n${run.stderr}`);
  const simSeconds = JSON.parse(run.stdout.trim().split("\n").at(-1)).sim_s;
  const readable = await fileReadable(file);
  const reader = await McapIndexedReader.Initialize({ readable });
  const byTopic = new Map();
  for await (const message of reader.readMessages({ topics: ["/strata/pose", "/strata/velocity"] })) {
    const topic = reader.channelsById.get(message.channelId).topic;
    if (!byTopic.has(topic)) byTopic.set(topic, []);
    byTopic.get(topic).push({ logTime: message.logTime, message: JSON.parse(new TextDecoder().decode(message.data)) });
  }
  const poses = byTopic.get("/strata/pose");
  // The body samples at 30 Hz of simulated time; the recording keeps every sample.
  assert.ok(Math.abs(poses.length - simSeconds * 30) <= simSeconds * 3 + 2, `${poses.length} poses in ${simSeconds} s`);
  const seconds = Number(poses.at(-1).logTime - poses[0].logTime) / 1e9;
  assert.ok(Math.abs(seconds - simSeconds) < 1.0, `timestamps are simulated time: ${seconds} s vs ${simSeconds} s`);
  assert.ok(byTopic.get("/strata/velocity").some((v) => Math.abs(v.message.linear_mps) > 0.01), "the base was driven");
  await readable.handle.close();
});
