"""The paper's baselines: Reverse Curriculum Generation (``rcg``) and HTS-CR
(``hts_cr``). Their algorithms are plain Python over abstract tasks and states; the
runner (``runner/``) plugs them into the same PPO training as the progressions."""
