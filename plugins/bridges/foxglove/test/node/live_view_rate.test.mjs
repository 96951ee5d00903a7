// The live view of a TurtleBot simulated faster than real time, through the Foxglove project's
// own client: poses arrive at no more than --foxglove-rate a wall second and end on the robot's
// last pose, every command log message arrives, and the --record file beside it keeps every
// sample. A rate out of range is refused by name.
import assert from "node:assert/strict";
import { spawnSync } from "node:child_process";
import { mkdtempSync, readdirSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { test } from "node:test";
import { McapIndexedReader } from "@mcap/core";
import { connectViewer, exited, fileReadable, freePort, sourceDir, startStrata, strata, waitFor } from "./support.mjs";

const world = join(sourceDir, "plugins/bridges/foxglove/test/worlds/foxglove_turtlebot.yaml");
const rate = 10;

async function recorded(file, topics) {
  const readable = await fileReadable(file);
  const reader = await McapIndexedReader.Initialize({ readable });
  const byTopic = new Map(topics.map((topic) => [topic, []]));
  for await (const message of reader.readMessages({ topics })) {
    const topic = reader.channelsById.get(message.channelId).topic;
    byTopic.get(topic).push(JSON.parse(new TextDecoder().decode(message.data)));
  }
  await readable.handle.close();
  return byTopic;
}

test("strata serve --foxglove-rate: poses thinned to the wall rate, the last one and every log entry delivered", async () => {
  const port = await freePort();
  const folder = mkdtempSync(join(tmpdir(), "strata-serve-rate-"));
  const domain = String(100 + ((process.pid + 37) % 100));
  const { child, ready } = startStrata(["serve", world, "--foxglove", `127.0.0.1:${port}`, "--foxglove-rate", String(rate),
    "--domain", domain, "--record", folder, "--quiet"]);
  await ready;
  let viewer;
  let seconds = 0;
  try {
    viewer = await connectViewer(port);
    await waitFor("the map", () => viewer.received("/strata/map").length > 0);
    const channel = viewer.client.advertise({ topic: "/strata/command", encoding: "json", schemaName: "strata.Command" });
    const started = Date.now();
    viewer.client.sendMessage(channel, new TextEncoder().encode(JSON.stringify({ id: "rate-1", text: "L1 agentInRegion agent0 room1", is_goal: true })));
    const result = await waitFor("the result", () => viewer.received("/strata/command_log").map((m) => m.message)
      .find((e) => e.kind === "result" && e.id === "rate-1" && e.status !== "grounded"), 300000);
    seconds = (Date.now() - started) / 1000;
    assert.equal(result.status, "succeeded", JSON.stringify(result));
    await new Promise((resolve) => setTimeout(resolve, 300)); // frames still on their way
  } finally {
    viewer?.close();
    child.kill("SIGTERM");
  }
  assert.equal(await exited(child), 0, child.stderrText);

  const live = viewer.received("/strata/pose").map((m) => m.message);
  const [file] = readdirSync(folder);
  const record = await recorded(join(folder, file), ["/strata/pose", "/strata/command_log"]);
  const all = record.get("/strata/pose");
  console.log(`${live.length} of ${all.length} poses shown in ${seconds.toFixed(2)} s at --foxglove-rate ${rate}`);
  // One a period at most, the first and the flush of the last one before the result beside it.
  assert.ok(live.length <= rate * (seconds + 1) + 3, `${live.length} poses in ${seconds} s`);
  assert.ok(live.length >= 2, "poses arrived");
  // The recording keeps every 30 Hz sample; the view ends where the robot ended.
  assert.ok(all.length >= live.length, `recorded ${all.length}`);
  assert.deepEqual(live.at(-1).pose.position, all.at(-1).pose.position);
  // The command log is never thinned: the viewer got exactly what the recording holds.
  const entries = (list) => list.filter((e) => e.id === "rate-1").map((e) => `${e.kind} ${e.status}`);
  assert.deepEqual(entries(viewer.received("/strata/command_log").map((m) => m.message)), entries(record.get("/strata/command_log")));
  assert.ok(entries(record.get("/strata/command_log")).includes("status executing"));
});

test("strata serve --foxglove-rate out of range is refused, naming the setting", () => {
  const run = spawnSync(strata, ["serve", world, "--foxglove", "127.0.0.1:1", "--foxglove-rate", "5000", "--domain", "7", "--quiet"],
    { encoding: "utf8", timeout: 120000 });
  assert.notEqual(run.status, 0);
  assert.match(run.stderr, /stream_rate_hz/, run.stderr);
  assert.match(run.stderr, /5000/, run.stderr);
});
