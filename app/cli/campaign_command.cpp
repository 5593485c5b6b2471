// `robosmc campaign CAMPAIGN.yaml --out DIR [--jobs N] [--resume] [--draws N] [--only I]
//  [--shard i/N] [--quiet] [--record]` and `robosmc campaign merge OUT SHARD_DIR...`
#include <iostream>
#include <memory>

#include "app/campaign/mpi_runner.hpp"
#include "app/campaign/run_campaign.hpp"
#include "app/cli/commands.hpp"
#include "app/papers/catalog.hpp"

namespace robosmc::app {

void add_campaign_command(CLI::App& cli, int& exit_code) {
  auto opts = std::make_shared<CampaignOptions>();
  auto only = std::make_shared<std::uint64_t>(0);
  auto* cmd = cli.add_subcommand(
      "campaign", "Run a scenario many times (grid and random draws, faults) with statistics");
  cmd->add_option("campaign", opts->file, "Campaign file (YAML; docs/campaigns.md)");
  cmd->add_option("--out", opts->out_dir, "Folder of campaign.sqlite and summary.json");
  cmd->add_option("--jobs", opts->jobs, "Runs in parallel (threads; under mpirun: 1 per process)")
      ->default_val(1);
  cmd->add_flag("--resume", opts->resume, "Continue the campaign in --out: run the missing runs");
  cmd->add_option("--draws", opts->draws, "Replace the file's number of draws (a quick look)");
  auto* only_option =
      cmd->add_option("--only", *only, "Re-run run I alone into DIR/runs/I/ (full output)");
  cmd->add_option("--shard", opts->shard, "Do only shard i of N (i/N, from 0), own database");
  cmd->add_flag("--quiet", opts->quiet, "No progress and no table");
  cmd->add_flag("--record", opts->record,
                "Write the replay file of every failed run into --out/replays/ (named in its "
                "record); with --only, of each controller of that run (docs/replay.md)");

  auto merge_out = std::make_shared<std::string>();
  auto shards = std::make_shared<std::vector<std::string>>();
  auto* merge =
      cmd->add_subcommand("merge", "Join shard folders of one campaign into a new folder");
  merge->add_option("out", *merge_out, "New folder for the merged campaign")->required();
  merge->add_option("shards", *shards, "Shard folders (each with campaign.sqlite)")->required();
  merge->add_flag("--quiet", opts->quiet, "No table");
  merge->callback([=, &exit_code] {
    exit_code = merge_campaign(*merge_out, *shards, opts->quiet, std::cout, std::cerr);
  });

  cmd->callback([=, &exit_code] {
    if (merge->parsed()) return;
    if (opts->file.empty() || opts->out_dir.empty()) {
      if (mpi_launch().rank == 0)  // under mpirun, one message
        std::cerr << "robosmc: campaign: expected a campaign file and --out DIR\n";
      exit_code = kExitBadInput;
      return;
    }
    if (only_option->count() > 0) opts->only = *only;
    exit_code = run_campaign(registry(), *opts, std::cout, std::cerr);
  });
}

}  // namespace robosmc::app
